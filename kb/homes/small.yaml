# A small built-in home (`--map small`) for tests and quick experiments: one
# kitchenette with a refrigerator, a base cupboard with a drawer above a door, a
# counter top and a table. Its individuals live in their own namespace, so it can
# be loaded together with the demo home.
#
# In their storage places: Milk3 (refrigerator), DinnerFork4 (drawer).
# Out of place: Cup1 on the counter, Cheese2 on the table.
homekb: 1
namespace: http://homekb.org/homes/small#
map: SmallHomeMap
label: homekb small home
time: 1700000000

rooms:
  - {name: Kitchenette, class: Kitchen, box: {x: [0, 3], y: [0, 3]}}

furniture:
  - name: Fridge1
    class: Refrigerator
    pose: {x: 0.35, y: 2.675, facing: -90}
    size: [0.65, 0.60, 1.40]
    parts:
      - name: FridgeDoor1
        size: [0.04, 0.596, 1.396]
        joint: {name: FridgeHinge1, type: hinged, side: left, max: 1.57}
        parts:
          - {name: FridgeHandle1, class: Handle, size: [0.03, 0.02, 0.25]}
    opening_trajectory: {name: FridgeTrajectory1, count: 5}

  - name: Cupboard1
    class: Cupboard
    pose: {x: 1.05, y: 2.70, facing: -90}
    size: [0.60, 0.60, 0.66]
    parts:
      - name: CupboardDoor1
        joint: {name: CupboardHinge1, type: hinged, side: right, max: 1.57}
        parts:
          - {name: CupboardHandle1, class: Handle, size: [0.03, 0.02, 0.15]}

  - name: Drawer1
    class: Drawer
    pose: {x: 1.05, y: 2.70, z: 0.76, facing: -90}
    size: [0.60, 0.60, 0.20]
    parts:
      - name: DrawerFront1
        joint: {name: DrawerSlider1, type: prismatic, max: 0.45}
        parts:
          - {name: DrawerHandle1, class: Handle, size: [0.03, 0.30, 0.02]}
    opening_trajectory: {name: DrawerTrajectory1, count: 4}

  - name: Counter1
    class: CounterTop
    label: counter
    pose: {x: 1.05, y: 2.675, z: 0.88, facing: -90}
    size: [0.65, 0.60, 0.04]

  - name: Table1
    class: KitchenTable
    pose: {x: 1.5, y: 1.0}
    size: [0.8, 0.8, 0.75]

objects:
  - {name: Cup1, class: Cup, on: Counter1, at: {y: 0.1}, size: [0.08, 0.08, 0.10]}
  - {name: Cheese2, class: Cheese, on: Table1, size: [0.10, 0.10, 0.05]}
  - {name: Milk3, class: CowsMilk-Product, in: Fridge1, size: [0.07, 0.07, 0.20]}
  - {name: DinnerFork4, class: DinnerFork, in: Drawer1, size: [0.20, 0.03, 0.02]}
