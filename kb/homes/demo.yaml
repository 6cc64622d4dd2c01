# homekb's built-in demo home (`--map demo`): an open-plan kitchen and living room.
#
# Map frame: x east, y north, z up, metres. The kitchen is x 0..5, the living room
# x 5..10, both y 0..4. The kitchen units stand against the north wall (y = 4) with
# their fronts facing south (facing: -90). Every box rests on the floor or on the
# surface below it; fronts sit on their carcass's front face; the floor in front of
# every unit is clear for a robot base (>= 1.4 m to the table).
#
# Contains the seed example of MISSION.md section 1: Drawer13 (a tall pull-out,
# width 0.289, depth 0.572, height 1.318) with its moving front Door16, prismatic
# joint Slider17, handle Handle18 and opening trajectory ArmTrajectory1, holding Cup67.
#
# Objects in their storage places: Cup67 (Drawer13), Cheese25, Butter26, Yogurt27
# (refrigerator), Cup34 (dishwasher), DinnerPlate44, Cup46 (cupboard), DinnerFork54
# (drawer), Cup94, Cup95 (wall cupboard), books in the shelf.
# Things inside a container stand off its centre line, so that no rule that looks at
# footprints takes the container to be "on" its contents.
# Objects out of place: Cup81 and DinnerFork83 on the counter, CowsMilk-Product101
# (milk) on the kitchen table, Cup114 on the coffee table, Book111 on the sofa.
homekb: 1
map: SemanticEnvironmentMap_DemoHome
label: homekb demo home
time: 1700000000

rooms:
  - name: Kitchen1
    class: Kitchen
    label: kitchen
    box: {x: [0, 5], y: [0, 4]}
  - name: LivingRoom1
    class: homekb:LivingRoom
    label: living room
    box: {x: [5, 10], y: [0, 4]}

furniture:
  # ------------------------------------------------------------ north wall, west end
  - name: Refrigerator20
    class: Refrigerator
    label: fridge
    pose: {x: 0.35, y: 3.675, facing: -90}
    size: {depth: 0.65, width: 0.60, height: 1.80}
    parts:
      - name: Door21
        size: {depth: 0.04, width: 0.596, height: 1.796}
        joint: {name: Hinge22, type: hinged, side: right, min: 0.0, max: 1.57}
        parts:
          - {name: Handle23, class: Handle, size: [0.03, 0.02, 0.30]}
    opening_trajectory: {name: ArmTrajectory24, count: 8}

  - name: Drawer13
    class: Drawer
    label: tall pull-out
    pose: {x: 0.8445, y: 3.714, facing: -90}
    size: {depth: 0.572, width: 0.289, height: 1.318}
    parts:
      - name: Door16
        class: Door
        joint: {name: Slider17, type: prismatic, min: 0.0, max: 0.48}
        parts:
          - {name: Handle18, class: Handle, size: [0.03, 0.20, 0.02], at: {z: 0.55}}
    opening_trajectory:
      name: ArmTrajectory1
      frame: local
      points:   # the gripper on the handle, pulling the front straight out (-x)
        - [-0.336, 0.0, 0.55]
        - [-0.410, 0.0, 0.55]
        - [-0.490, 0.0, 0.55]
        - [-0.570, 0.0, 0.55]
        - [-0.650, 0.0, 0.55]
        - [-0.730, 0.0, 0.55]
        - [-0.800, 0.0, 0.55]

  # ------------------------------------------------- base units under the counter
  - name: Dishwasher30
    class: Dishwasher
    label: dishwasher
    pose: {x: 1.35, y: 3.70, facing: -90}
    size: {depth: 0.60, width: 0.60, height: 0.86}
    parts:
      - name: Door31
        size: {depth: 0.04, width: 0.596, height: 0.74}
        at: {z: 0.055}   # a 10 cm kick plate below the door, so it opens clear of the floor
        joint: {name: Hinge32, type: hinged, side: bottom, min: 0.0, max: 1.57}
        parts:
          - {name: Handle33, class: Handle, size: [0.03, 0.40, 0.02]}
    opening_trajectory: {name: ArmTrajectory35, count: 8}

  - name: Cupboard40
    class: Cupboard
    label: cupboard
    pose: {x: 1.95, y: 3.70, facing: -90}
    size: {depth: 0.60, width: 0.60, height: 0.86}
    parts:
      - name: Door41
        joint: {name: Hinge42, type: hinged, side: right, min: 0.0, max: 1.75}
        parts:
          - {name: Handle43, class: Handle, size: [0.03, 0.02, 0.20], at: {y: 0.25, z: 0.30}}
    opening_trajectory: {name: ArmTrajectory47, count: 8}

  - name: Drawer50
    class: Drawer
    label: cutlery drawer
    pose: {x: 2.55, y: 3.70, z: 0.77, facing: -90}
    size: {depth: 0.60, width: 0.60, height: 0.18}
    parts:
      - name: Door51
        joint: {name: Slider52, type: prismatic, min: 0.0, max: 0.45}
        parts:
          - {name: Handle53, class: Handle, size: [0.03, 0.30, 0.02]}
    opening_trajectory: {name: ArmTrajectory56, count: 6}

  - name: Drawer57
    class: Drawer
    pose: {x: 2.55, y: 3.70, z: 0.53, facing: -90}
    size: {depth: 0.60, width: 0.60, height: 0.30}
    parts:
      - name: Door58
        joint: {name: Slider59, type: prismatic, min: 0.0, max: 0.45}
        parts:
          - {name: Handle60, class: Handle, size: [0.03, 0.30, 0.02]}

  - name: Drawer61
    class: Drawer
    pose: {x: 2.55, y: 3.70, z: 0.19, facing: -90}
    size: {depth: 0.60, width: 0.60, height: 0.38}
    parts:
      - name: Door62
        joint: {name: Slider63, type: prismatic, min: 0.0, max: 0.45}
        parts:
          - {name: Handle64, class: Handle, size: [0.03, 0.30, 0.02], at: {z: 0.12}}

  - name: Oven70
    class: Oven
    label: oven
    pose: {x: 3.15, y: 3.70, facing: -90}
    size: {depth: 0.60, width: 0.60, height: 0.86}
    parts:
      - name: Door71
        size: {depth: 0.04, width: 0.596, height: 0.60}
        at: {z: 0.128}
        joint: {name: Hinge72, type: hinged, side: bottom, min: 0.0, max: 1.57}
        parts:
          - {name: Handle73, class: Handle, size: [0.03, 0.45, 0.02]}

  - name: CounterTop80
    class: CounterTop
    label: Counter
    pose: {x: 2.25, y: 3.675, z: 0.88, facing: -90}
    size: {depth: 0.65, width: 2.40, height: 0.04}

  # ------------------------------------------------------ wall cupboard above it
  - name: Cupboard90
    class: Cupboard
    label: wall cupboard
    pose: {x: 1.45, y: 3.825, z: 1.75, facing: -90}
    size: {depth: 0.35, width: 0.80, height: 0.70}
    parts:
      - name: Door91
        joint: {name: Hinge92, type: hinged, side: left, min: 0.0, max: 1.75}
        parts:
          - {name: Handle93, class: Handle, size: [0.03, 0.02, 0.20], at: {y: -0.35, z: -0.22}}

  # ------------------------------------------------------------- kitchen table
  - name: KitchenTable100
    class: KitchenTable
    label: kitchen table
    pose: {x: 2.4, y: 1.5, yaw: 0}
    size: {depth: 0.80, width: 1.40, height: 0.75}

  # -------------------------------------------------------------- living room
  - name: Sofa110
    class: Sofa-PieceOfFurniture
    label: sofa
    pose: {x: 7.5, y: 3.55, facing: -90}
    size: {depth: 0.90, width: 2.00, height: 0.45}

  - name: CoffeeTable112
    class: CoffeeTable-PieceOfFurniture
    label: coffee table
    pose: {x: 7.5, y: 1.7, facing: -75}
    size: {depth: 0.60, width: 1.10, height: 0.45}

  - name: Shelf115
    class: homekb:Bookshelf
    label: bookshelf
    pose: {x: 9.825, y: 2.0, facing: 180}
    size: {depth: 0.35, width: 1.00, height: 1.80}

objects:
  # the seed example: Cup67 stands inside Drawer13
  - {name: Cup67, class: Cup, in: Drawer13, at: {x: 0.05, y: 0.0},
     size: {depth: 0.08, width: 0.08, height: 0.10}}

  # in their storage places
  - {name: Cheese25, class: Cheese, in: Refrigerator20, at: {y: 0.15}, size: [0.10, 0.10, 0.05]}
  - {name: Butter26, class: Butter, in: Refrigerator20, at: {x: 0.1, y: 0.0}, size: [0.10, 0.06, 0.04]}
  - {name: Yogurt27, class: Yogurt, in: Refrigerator20, at: {y: -0.15}, size: [0.07, 0.07, 0.08]}
  - {name: Cup34, class: Cup, in: Dishwasher30, at: {y: 0.1}, size: [0.08, 0.08, 0.10]}
  - {name: DinnerPlate44, class: DinnerPlate, in: Cupboard40, at: {x: 0.05, y: 0.14},
     size: [0.25, 0.25, 0.02]}
  - {name: BreakfastCereal45, class: BreakfastCereal, in: Cupboard40, at: {x: 0.05, y: -0.15},
     size: [0.08, 0.20, 0.30]}
  - {name: Cup46, class: Cup, in: Cupboard40, at: {x: -0.18, y: 0.12}, size: [0.08, 0.08, 0.10]}
  - {name: DinnerFork54, class: DinnerFork, in: Drawer50, at: {y: 0.10}, size: [0.20, 0.03, 0.02]}
  - {name: Saucer65, class: Saucer, in: Drawer61, at: {x: 0.1, y: 0.12}, size: [0.15, 0.15, 0.02]}
  - {name: Cup94, class: Cup, in: Cupboard90, at: {y: 0.2}, size: [0.08, 0.08, 0.10]}
  - {name: Cup95, class: Cup, in: Cupboard90, at: {y: -0.2}, size: [0.08, 0.08, 0.10]}
  - {name: Book116, class: BookCopy, in: Shelf115, at: {y: 0.10}, size: [0.15, 0.03, 0.22]}
  - {name: Book117, class: BookCopy, in: Shelf115, at: {y: 0.14}, size: [0.15, 0.03, 0.22]}

  # out of place
  - {name: Cup81, class: Cup, on: CounterTop80, at: {x: -0.1, y: 0.6}, size: [0.08, 0.08, 0.10]}
  - {name: DinnerFork83, class: DinnerFork, on: CounterTop80, at: {x: -0.1, y: -0.3},
     size: [0.20, 0.03, 0.02]}
  - {name: CowsMilk-Product101, class: CowsMilk-Product, label: milk, on: KitchenTable100,
     at: {x: 0.1, y: 0.3}, size: [0.07, 0.07, 0.20]}
  - {name: DinnerPlate102, class: DinnerPlate, on: KitchenTable100, at: {x: -0.15, y: -0.2},
     size: [0.25, 0.25, 0.02]}
  - {name: Book111, class: BookCopy, on: Sofa110, at: {x: 0.1, y: 0.4, yaw: 20},
     size: [0.22, 0.15, 0.03]}
  - {name: RemoteControl113, class: homekb:RemoteControl, on: CoffeeTable112,
     at: {x: 0.0, y: 0.25}, size: [0.18, 0.05, 0.02]}
  - {name: Cup114, class: Cup, on: CoffeeTable112, at: {x: 0.05, y: -0.3},
     size: [0.08, 0.08, 0.10]}
