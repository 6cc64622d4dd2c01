# The request corpus of homekb ask: each request with its expected interpretation.
#
# Fields: text; map (demo unless given: a built-in name or a key of `maps` below);
# intent; status (ok, ambiguous, search, negated, impossible; `error: true` for bad
# input: the CLI exits 2); goal (exact planner goal, null for none) or goal_one_of;
# objects (each {individual: local name} and/or {class: CURIE}, in order; `min_confidence`
# optional); except (local names of the excepted individuals); target (local name or
# CURIE); steps (the intent of each step, for sequences); negated (the intent a negation
# refused); query (keys that must equal); answer (words the answer must contain);
# search: true (a search plan must be produced).
#
# On the demo home the robot starts at (5.0, 2.0), between the kitchen and the living
# room; "the nearest" is by straight-line distance from there.

maps:
  # A recycling station (MISSION.md section 5): two tables (regions) with bottles, cans
  # and a pouch, a bottle bin, a can bin, a small general bin, a cupboard and a mug.
  recycling: |
    homekb: 1
    namespace: http://homekb.org/homes/recycling#
    map: RecyclingStationMap
    label: recycling station
    time: 1700000000
    rooms:
      - {name: Utility1, class: Kitchen, label: utility room, box: {x: [0, 6], y: [0, 4]}}
    furniture:
      - {name: TableA, class: Table-PieceOfFurniture, label: left table, pose: {x: 1.5, y: 3.4, facing: -90}, size: {depth: 0.8, width: 1.2, height: 0.75}}
      - {name: TableB, class: Table-PieceOfFurniture, label: right table, pose: {x: 4.5, y: 3.4, facing: -90}, size: {depth: 0.8, width: 1.2, height: 0.75}}
      - {name: BottleBin1, class: homekb:BottleBin, pose: {x: 2.5, y: 0.4, facing: 90}, size: {depth: 0.5, width: 0.5, height: 0.6}}
      - {name: CanBin1, class: homekb:CanBin, pose: {x: 3.5, y: 0.4, facing: 90}, size: {depth: 0.5, width: 0.5, height: 0.6}}
      - {name: SmallBin1, class: TrashContainer, label: small bin, pose: {x: 5.5, y: 0.3, facing: 90}, size: {depth: 0.15, width: 0.15, height: 0.2}}
      - {name: Cupboard1, class: Cupboard, label: cupboard, pose: {x: 0.3, y: 1.5, facing: 0}, size: {depth: 0.5, width: 0.8, height: 0.9}}
    objects:
      - {name: Bottle1, class: homekb:Bottle, on: TableA, at: {x: 0.1, y: -0.4}, size: [0.07, 0.07, 0.25]}
      - {name: Bottle2, class: homekb:Bottle, on: TableB, at: {x: 0.1, y: 0.3}, size: [0.07, 0.07, 0.25]}
      - {name: Can1, class: homekb:Can, on: TableA, at: {x: -0.1, y: 0.2}, size: [0.066, 0.066, 0.12]}
      - {name: Can2, class: homekb:Can, on: TableB, at: {x: -0.1, y: -0.3}, size: [0.066, 0.066, 0.12]}
      - {name: Pouch1, class: homekb:Pouch, on: TableB, at: {x: 0.15, y: -0.1}, size: [0.02, 0.12, 0.18]}
      - {name: Mug1, class: DrinkingMug, on: TableB, at: {x: -0.2, y: 0.4}, size: [0.09, 0.09, 0.10]}

# Real KnowRob maps, read in place from ../shared/data (requests on them are skipped
# when it is absent): the CCRL2 kitchen with its everyday objects (buttermilk1 is in
# Oven19, misplaced; milk1, cheese1, sausage1 are in Refrigerator67).
  # A pantry with its cupboard door standing open and a closed drawer.
  pantry: |
    homekb: 1
    namespace: http://homekb.org/homes/pantry#
    map: PantryMap
    time: 1700000000
    rooms:
      - {name: Pantry1, class: Kitchen, label: pantry, box: {x: [0, 3], y: [0, 3]}}
    furniture:
      - name: Cupboard1
        class: Cupboard
        label: cupboard
        pose: {x: 1.0, y: 2.7, facing: -90}
        size: {depth: 0.6, width: 0.6, height: 0.9}
        parts:
          - name: Door1
            joint: {name: Hinge1, type: hinged, side: right, min: 0.0, max: 1.6, value: 1.2}
      - name: Drawer1
        class: Drawer
        label: drawer
        pose: {x: 2.0, y: 2.7, z: 0.7, facing: -90}
        size: {depth: 0.6, width: 0.6, height: 0.2}
        parts:
          - name: Front1
            joint: {name: Slider1, type: prismatic, min: 0.0, max: 0.45}
      - {name: Table1, class: Table-PieceOfFurniture, label: table, pose: {x: 1.5, y: 0.8}, size: {depth: 0.8, width: 1.2, height: 0.75}}
    objects:
      - {name: Cup1, class: Cup, on: Table1, size: [0.08, 0.08, 0.10]}
shared_maps:
  ccrl2: [knowrob/ccrl2_semantic_map.owl, knowrob/ccrl2_map_objects.owl]

requests:
  # ------------------------------------------------------------------ bring
  - text: bring me the water bottle
    intent: bring
    status: search
    goal: bring knowrob:DrinkingBottle
    objects: [{class: knowrob:DrinkingBottle, min_confidence: 0.9}]
    search: true
  - text: could you get me some water?
    intent: bring
    status: search
    goal: bring knowrob:Water
    objects: [{class: knowrob:Water}]
    search: true
  - text: I need a drink of water
    intent: bring
    status: search
    goal: bring knowrob:Water
    objects: [{class: knowrob:Water}]
    search: true
  - text: fetch the milk
    intent: bring
    goal: bring CowsMilk-Product101
    objects: [{individual: CowsMilk-Product101}]
  - text: get me the remote control, please
    intent: bring
    goal: bring RemoteControl113
    objects: [{individual: RemoteControl113, class: homekb:RemoteControl}]
  - text: bring me a cup
    intent: bring
    status: ok
    goal: bring Cup114
    objects: [{individual: Cup114, class: knowrob:Cup}]
  # "the nearest cup" is what "a cup" is: the nearest, named without asking
  - text: bring me the closest cup
    intent: bring
    status: ok
    goal: bring Cup114
    objects: [{individual: Cup114, class: knowrob:Cup}]
  - text: where is the nearest cup
    intent: find
    status: ok
    goal: find Cup114
  - text: put the fork in the nearest drawer
    intent: put
    goal: (in DinnerFork83 Drawer50)
    target: Drawer50
  - text: bring me the cup
    intent: bring
    status: ambiguous
    goal: bring Cup114
    answer: [there are 7 cups, Cup81, the nearest]
  - text: bring me the cup from the kitchen
    intent: bring
    status: ambiguous
    goal: bring Cup46
    answer: [there are 6 cups]
  - text: bring me the full cup
    intent: bring
    status: ambiguous
    goal: bring Cup114
    answer: [there are 7 cups, the map does not say which is full]
  - text: bring me the red cup
    intent: bring
    status: ambiguous
    goal: bring Cup114
    answer: [there are 7 cups, the map records no colour for them]
  - text: hand me the cheese
    intent: bring
    goal: bring Cheese25
  - text: can I have the yogurt?
    intent: bring
    goal: bring Yogurt27
  - text: would you mind bringing me the book on the sofa
    intent: bring
    status: ok
    goal: bring Book111
  - text: bring me the milk and the cheese
    intent: bring
    goal: (then (bring CowsMilk-Product101) (bring Cheese25))
    objects: [{individual: CowsMilk-Product101}, {individual: Cheese25}]
  - text: give me two cups
    intent: bring
    goal: (then (bring Cup114) (bring Cup46))
    objects: [{class: knowrob:Cup, min_confidence: 0.9}, {class: knowrob:Cup}]
  - text: pick up the fork on the counter
    intent: bring
    goal: (holding DinnerFork83)
  - text: I'm thirsty
    intent: bring
    goal: bring CowsMilk-Product101
  - text: bring me the dog
    intent: bring
    error: true
    answer: [I don't see any dogs here]
  - text: bring me the cup on the sofa
    error: true
    answer: [I see 7 cups, but none is on the sofa]
  - text: bring me the cup next to the sink
    error: true
    answer: [there is no sink here]
  - text: bring me the unicorn
    error: true
    answer: [I don't see any unicorns here]
  # ------------------------------------------------------------------ find
  - text: where is my tennis ball?
    intent: find
    status: search
    goal: find knowrob:Ball
    objects: [{class: knowrob:Ball, min_confidence: 0.9}]
    search: true
  - text: where is the milk?
    intent: find
    goal: find CowsMilk-Product101
    answer: [on the kitchen table]
    search: true
  - text: where is CowsMilk-Product101
    intent: find
    goal: find CowsMilk-Product101
    answer: [on the kitchen table]
    search: true
  - text: find the remote
    intent: find
    goal: find RemoteControl113
  - text: where are my keys?
    intent: find
    status: search
    goal: find homekb:Keys
    search: true
  - text: do you know where the cheese is?
    intent: find
    goal: find Cheese25
    answer: [in the fridge]
  - text: any idea where my keys are?
    intent: find
    goal: find homekb:Keys
    search: true
  # "did" asks where it went, "does" where it belongs
  - text: where'd the butter go
    intent: find
    goal: find Butter26
  - text: have you seen my book?
    intent: find
    status: ambiguous
    goal: find Book111
  - text: look for the cereal
    intent: find
    goal: find BreakfastCereal45
  - text: where did I put the butter?
    intent: find
    goal: find Butter26
  - text: where can I find a glass?
    intent: find
    status: search
    goal: find knowrob:DrinkingGlass
    search: true
  - text: where is the frisbee
    intent: find
    status: search
    goal: find knowrob:Toy
    search: true
  # ------------------------------------------------------------------ put
  - text: put the cup on the counter in the drawer
    intent: put
    status: ambiguous
    goal: (in Cup81 Drawer13)
    objects: [{individual: Cup81}]
    target: Drawer13
  - text: put the milk in the fridge
    intent: put
    status: ok
    goal: (in CowsMilk-Product101 Refrigerator20)
    target: Refrigerator20
  - text: place the fork on the counter in the cutlery drawer
    intent: put
    goal: (in DinnerFork83 Drawer50)
    target: Drawer50
  - text: move the book on the sofa to the bookshelf
    intent: put
    goal: (in Book111 Shelf115)
  - text: put the plate from the kitchen table into the dishwasher
    intent: put
    goal: (in DinnerPlate102 Dishwasher30)
  - text: put the remote on the sofa
    intent: put
    goal: (on RemoteControl113 Sofa110)
  # "on" a container with nothing to open is on its shelves: in it, as the planner has it
  - text: put the book on the sofa on the bookshelf
    intent: put
    goal: (in Book111 Shelf115)
  - text: put the milk in the dishwasher
    intent: put
    goal: (in CowsMilk-Product101 Dishwasher30)
    answer: [usually kept in a refrigerator]
  - text: put the cup on the counter on the kitchen table
    intent: put
    goal: (on Cup81 KitchenTable100)
  - text: please bring the book on the sofa to the living room
    intent: put
    goal: (in Book111 Shelf115)
    target: LivingRoom1
  - text: put the cup that is on the counter in the dishwasher
    intent: put
    goal: (in Cup81 Dishwasher30)
  - text: take the cheese out of the fridge
    intent: bring
    goal: (holding Cheese25)
  - text: take the milk out of the fridge
    error: true
    answer: [I see the milk (CowsMilk-Product101), but it is not in or on the fridge]
  # a person as where to: the map has no people, so only "to me" is done
  - text: give the cup to Fred
    intent: put
    status: impossible
    goal: null
    answer: [I can only bring things to you, where Fred is, bring me the cup]
  - text: take the milk to my mum
    intent: put
    status: impossible
    goal: null
    answer: [where your mum is]
  - text: give the books to the kids
    intent: put
    status: impossible
    answer: [where the kids are]
  - text: bring the cup to him
    intent: put
    status: impossible
    answer: [where he is]
  - text: hand the cup to me
    intent: bring
    goal: bring Cup114
  - text: give the cup to the dishwasher
    intent: put
    goal: (in Cup114 Dishwasher30)
  # where to, not said: asked back
  - text: put the milk
    error: true
    answer: ["Where should I put the milk?", "'put the milk away'"]
  - text: please move the books
    error: true
    answer: ["Where should I put the books?"]
  # fewer than none
  - text: bring me -1 cups
    error: true
    answer: ["'-1 cups' is fewer than none"]
  # a word typed twice
  - text: bring me the the milk
    intent: bring
    goal: bring CowsMilk-Product101
  # a later step starts where an earlier one leaves the thing
  - text: put the milk in the fridge and then bring it to me
    steps: [put, bring]
    goal: (then (in CowsMilk-Product101 Refrigerator20) (bring CowsMilk-Product101))
    answer: ["2. I'll bring you the milk (CowsMilk-Product101), from the fridge (Refrigerator20), where step 1 puts it."]
  # none of the kind, but kin of it: said, not guessed
  - text: put the mug in the dishwasher
    error: true
    answer: ["I don't see any mugs here, but I see 7 cups (a mug is a kind of cup)"]
  - text: put the glass in the dishwasher
    error: true
    answer: ["but I see 7 cups (drinking vessels, as a glass is)"]
  - text: do not tidy up the kitchen
    intent: none
    status: negated
    goal: null
    target: Kitchen1
    answer: ["All right, I won't tidy up the kitchen."]
  - text: put the cup under the table
    intent: put
    status: impossible
    goal: null
    answer: [in or on something]
  - text: put the bottle on the left table in the small bin
    map: recycling
    intent: put
    status: impossible
    goal: null
    answer: [does not fit, SmallBin1]
  - text: put the cup in the flurble
    error: true
    answer: [I don't know what 'the flurble' is]
  - text: put it in the fridge
    error: true
  # one put: getting it is how the put begins (until 2026-12-23 this was a bring, then
  # the put; "bring me the milk and put it ..." still brings first)
  - text: get the milk and put it in the fridge
    intent: put
    steps: [put]
    goal: (in CowsMilk-Product101 Refrigerator20)
  # "load the dishwasher": what is out of place and kept there (storage rules), or put
  # there when dirty (the fork on the counter), goes in
  - text: load the dishwasher
    intent: put
    target: Dishwasher30
    goal: (and (in Cup114 Dishwasher30) (in Cup81 Dishwasher30) (in DinnerFork83 Dishwasher30) (in DinnerPlate102 Dishwasher30))
    objects: [{individual: Cup114}, {individual: Cup81}, {individual: DinnerFork83}, {individual: DinnerPlate102}]
    answer: [I'll load the dishwasher (Dishwasher30) with]
  - text: please fill the dishwasher except the plates
    intent: put
    goal: (and (in Cup114 Dishwasher30) (in Cup81 Dishwasher30) (in DinnerFork83 Dishwasher30))
    except: [DinnerPlate102, DinnerPlate44]
  - text: load the fridge
    intent: put
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: load the sofa
    intent: put
    goal: null
    answer: [Nothing out of place belongs on the sofa (Sofa110)]
  - text: load the bathtub
    error: true
    answer: [There is no bathtub here (knowrob:Bathtub) to load]
  - text: load the dishwasher with the plates
    intent: put
    goal: (and (in DinnerPlate102 Dishwasher30) (in DinnerPlate44 Dishwasher30))
  - text: load the plate into the dishwasher
    intent: put
    goal: (in DinnerPlate102 Dishwasher30)
  # "put the cup down": onto the nearest table or counter, unless something holds it
  # already (in or on furniture: the cereal in its cupboard is down, not to be moved)
  - text: put the cereal down
    intent: put
    goal: null
    answer: [BreakfastCereal45 is already down, in the cupboard (Cupboard40)]
  - text: put down everything
    intent: put
    goal: null
    answer: [are down already, in or on furniture]
  - text: put everything down except the cups
    intent: put
    goal: null
    except: [Cup114, Cup34, Cup46, Cup67, Cup81, Cup94, Cup95]
  # "put it down" after picking it up in the same request: held, so it goes down
  - text: put the cup down on the table
    intent: put
    goal: (on Cup46 KitchenTable100)
  - text: put down the milk
    intent: put
    goal: null
    answer: [CowsMilk-Product101 is already down, on the kitchen table (KitchenTable100)]
  - text: pick up the cereal and then put it down
    intent: bring
    steps: [bring, put]
    goal: (then (holding BreakfastCereal45) (on BreakfastCereal45 CounterTop80))
  - text: weigh the cereal and then put it down
    steps: [weigh, put]
    goal: (then (holding BreakfastCereal45) (on BreakfastCereal45 CounterTop80))
  - text: put the cereal and the milk down
    intent: put
    goal: null
    answer: [BreakfastCereal45 is already down, in the cupboard, CowsMilk-Product101 is already down]
  # "set the table": the ontology's parts of a place setting (homekb:settingPart), one
  # per person, the nearest first, counting what is on the table already (DinnerPlate102)
  - text: set the table
    intent: put
    target: KitchenTable100
    goal: (and (on Cup46 KitchenTable100) (on DinnerFork83 KitchenTable100))
    objects: [{individual: Cup46, class: knowrob:DrinkingVessel}, {individual: DinnerFork83, class: knowrob:Fork-SilverwarePiece}]
    answer: [DinnerPlate102 is on it already, there is no knife here]
  - text: could you lay the table for two?
    intent: put
    goal: >-
      (and (on DinnerPlate44 KitchenTable100) (on Cup46 KitchenTable100) (on Cup81
      KitchenTable100) (on DinnerFork83 KitchenTable100) (on DinnerFork54 KitchenTable100))
  - text: set the table for 3 people
    intent: put
    answer: [there are only 2 plates, only 2 forks and no knife here]
  - text: set the coffee table
    intent: put
    goal: (and (on DinnerPlate102 CoffeeTable112) (on DinnerFork83 CoffeeTable112))
    answer: [Cup114 is on it already]
  - text: set the cup on the table
    intent: put
    goal: (on Cup46 KitchenTable100)
  # what a put is for changes nothing in where it goes
  - text: set the cup on the table for dinner
    intent: put
    goal: (on Cup46 KitchenTable100)
  - text: put the milk in the fridge for later
    intent: put
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: put the forks on the table for the kids
    intent: put
    goal: (and (on DinnerFork83 KitchenTable100) (on DinnerFork54 KitchenTable100))
  - text: leave the cup on the table for dinner
    intent: put
    goal: (on Cup46 KitchenTable100)
  - text: put the milk away for later
    intent: put-away
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: bring me the milk for breakfast
    intent: bring
    goal: bring CowsMilk-Product101
  - text: set both tables
    intent: put
    goal: (and (on Cup46 KitchenTable100) (on DinnerFork83 KitchenTable100))
    answer: [I set one table at a time]
  - text: set the table for dinner for two
    intent: put
    goal: >-
      (and (on DinnerPlate44 KitchenTable100) (on Cup46 KitchenTable100) (on Cup81
      KitchenTable100) (on DinnerFork83 KitchenTable100) (on DinnerFork54 KitchenTable100))
  - text: set the table for the kids
    error: true
    answer: [I don't know how many people 'kids' is]
  # of "X of Y" with no Y in the home, "of" says what X is about
  - text: bring me a book of poems
    intent: bring
    goal: bring Book111
  - text: bring me the remote of the tv
    intent: bring
    goal: bring RemoteControl113
  - text: bring me the milk of the fridge
    error: true
    answer: [I see the milk (CowsMilk-Product101), but it is not in or on the fridge.]
  # only what was picked up goes down
  - text: pick up the cups and put them down
    steps: [bring, put]
    goal: (then (holding Cup114) (on Cup114 CoffeeTable112))
  # the open is answered; the bring stands
  - text: open the fridge and bring me the milk
    steps: [none, bring]
    goal: bring CowsMilk-Product101
  - text: where did the cups belong
    intent: query
    goal: null
  - text: bring me the farthest cup
    intent: bring
    goal: bring Cup67
    answer: [I took Cup67, the farthest of 7 from me]
  - text: put the farthest cup in the dishwasher
    intent: put
    goal: (in Cup67 Dishwasher30)
  - text: tell me how heavy the pouch is
    map: recycling
    intent: weigh
    goal: (holding Pouch1)
  - text: tell me where you are
    intent: query
  # "set the table with X": those on it, not a place setting
  - text: set the table with a plate and a fork
    intent: put
    goal: (and (on DinnerPlate44 KitchenTable100) (on DinnerFork83 KitchenTable100))
  - text: set the sofa
    intent: put
    status: impossible
    answer: [I can set a table, and the sofa (Sofa110) is not one]
  # what another step spares, "load" and "set the table" leave too (as tidy does)
  - text: don't touch the cups and load the dishwasher
    steps: [none, put]
    goal: (and (in DinnerFork83 Dishwasher30) (in DinnerPlate102 Dishwasher30))
    answer: [leaving out Cup114 and Cup81]
  - text: leave the plate alone and set the table for two
    steps: [none, put]
    goal: >-
      (and (on Cup46 KitchenTable100) (on Cup81 KitchenTable100) (on DinnerFork83
      KitchenTable100) (on DinnerFork54 KitchenTable100))
  - text: don't touch the cups and set the table
    steps: [none, put]
    goal: (on DinnerFork83 KitchenTable100)
    answer: [there is no drinking vessel I may move and no knife here]
  # the excepted named are those it would have loaded
  - text: load the dishwasher except the cups
    intent: put
    goal: (and (in DinnerFork83 Dishwasher30) (in DinnerPlate102 Dishwasher30))
    answer: [leaving out Cup114 and Cup81.]
  - text: set a table for twelve
    intent: put
    answer: [for 12 people]
  - text: set the table for dinner
    intent: put
    goal: (and (on Cup46 KitchenTable100) (on DinnerFork83 KitchenTable100))
  - text: set the table for everyone
    error: true
    answer: [I don't know how many people 'everyone' is]
  - text: set the table for 0
    error: true
    answer: [A table set for no one needs nothing on it]
  - text: don't set the table
    intent: none
    negated: put
    answer: [All right, I won't set the table.]
  # "setting" after a noun is a noun, as is "down" between two
  - text: where is the place setting
    error: true
    answer: [I don't see any place settings here]
  - text: put the goose down pillow on the sofa
    error: true
    answer: [I don't see any goose down pillows here]
  - text: thank you for the milk
    intent: none
    answer: [You're welcome]
  # what the thanks are for ends where a request begins
  - text: thanks for the help bring me the milk
    intent: bring
    goal: bring CowsMilk-Product101
  - text: thanks for putting the milk away
    intent: none
    goal: null
  - text: thanks for your help, now bring me the cheese
    intent: bring
    goal: bring Cheese25
  - text: let me know where the milk is
    intent: find
    goal: find CowsMilk-Product101
  # a place whose landmark the home lacks: said so, not "there is no drawer"
  - text: put the fork in the drawer left of the sink
    error: true
    answer: [I see 4 drawers, but there is no sink here.]
  # "of" after a word that does not measure: a part of the landmark, or in or on it
  - text: put the milk in the top shelf of the fridge
    error: true
    answer: [I see the bookshelf (Shelf115), but it is not part of the fridge.]
  - text: where is the handle of the fridge
    intent: find
    objects: [{individual: Handle23}]
  # "with" is the converse: what it names is a part of it, or in or on it (in, if it is
  # in anything: the forks are in the upper drawer, on the one under it)
  - text: where is the drawer with the forks
    intent: find
    objects: [{individual: Drawer50}]
  - text: find the table with the milk
    intent: find
    objects: [{individual: KitchenTable100}]
  - text: bring me the cup with a handle
    error: true
    answer: [I see 7 cups, but none has the handle.]
  # the words before the head noun may name its whole: "the fridge door" is the fridge's
  - text: where is the fridge door
    intent: find
    objects: [{individual: Door21}]
    answer: [Door21 is part of the fridge (Refrigerator20).]
  - text: bring me a glass of water
    intent: bring
    goal: bring knowrob:Water
    search: true
  # an attribute homekb does not judge: the cups named are cups, and the answer says so
  - text: put the dirty cup in the dishwasher
    intent: put
    goal: (in Cup114 Dishwasher30)
    answer: [there are 7 cups, the map does not say which is dirty]
  # an attribute the map does not decide is said, for one thing or all of them too
  - text: bring me a cold drink
    intent: bring
    goal: bring CowsMilk-Product101
    answer: [the map does not say whether it is cold]
  - text: put the dirty plates in the dishwasher
    intent: put
    goal: (and (in DinnerPlate102 Dishwasher30) (in DinnerPlate44 Dishwasher30))
    answer: [the map does not say which are dirty]
  # ------------------------------------------------------------------ put away
  - text: put the milk away
    intent: put-away
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: put the books away
    intent: put-away
    goal: (in Book111 Shelf115)
    answer: [already]
  - text: put everything away
    intent: put-away
    goal: tidy
  - text: put everything away except the cups
    intent: put-away
    goal: >-
      (and (in CowsMilk-Product101 Refrigerator20) (in Book111 Shelf115) (or (in DinnerPlate102
      Cupboard40) (in DinnerPlate102 Drawer50) (in DinnerPlate102 Drawer57) (in DinnerPlate102
      Drawer61) (in DinnerPlate102 Dishwasher30) (in DinnerPlate102 Cupboard90) (in DinnerPlate102
      Drawer13)) (or (in DinnerFork83 Drawer50) (in DinnerFork83 Drawer57) (in DinnerFork83
      Drawer61) (in DinnerFork83 Drawer13)))
    except: [Cup114, Cup34, Cup46, Cup67, Cup81, Cup94, Cup95]
  - text: put everything away except the mugs
    intent: put-away
    goal: tidy
    except: []
    answer: [no mugs here to leave out]
  - text: put everything away except the mugs
    map: recycling
    intent: put-away
    goal: >-
      (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1) (in Can1 CanBin1) (in Can2 CanBin1)
      (in Pouch1 CanBin1))
    except: [Mug1]
  - text: put everything away
    map: recycling
    intent: put-away
    goal: tidy
  - text: put the fork away
    intent: put-away
    status: ambiguous
    goal: (or (in DinnerFork83 Drawer50) (in DinnerFork83 Drawer57) (in DinnerFork83 Drawer61) (in DinnerFork83 Drawer13))
    answer: [out of place]
  - text: put the cup back
    intent: put-away
    status: ambiguous
    objects: [{individual: Cup114}]
  - text: put away the plate on the kitchen table
    intent: put-away
    objects: [{individual: DinnerPlate102}]
  - text: clear the kitchen table
    intent: put-away
    goal: >-
      (and (in CowsMilk-Product101 Refrigerator20) (or (in DinnerPlate102 Cupboard40) (in
      DinnerPlate102 Drawer50) (in DinnerPlate102 Drawer57) (in DinnerPlate102 Drawer61) (in
      DinnerPlate102 Dishwasher30) (in DinnerPlate102 Cupboard90) (in DinnerPlate102 Drawer13)))
  - text: store the cheese
    intent: put-away
    goal: null
    answer: [already where it belongs]
  - text: put the cups away
    intent: put-away
    objects: [{individual: Cup114}, {individual: Cup81}]
  # ------------------------------------------------------------------ tidy
  - text: tidy up
    intent: tidy
    goal: tidy
  - text: tidy up the kitchen
    intent: tidy
    target: Kitchen1
    goal: >-
      (and (in CowsMilk-Product101 Refrigerator20) (or (in Cup81 Cupboard90) (in Cup81
      Dishwasher30) (in Cup81 Cupboard40) (in Cup81 Drawer13) (in Cup81 Drawer50) (in Cup81
      Drawer57) (in Cup81 Drawer61)) (or (in DinnerFork83 Drawer50) (in DinnerFork83 Drawer57) (in
      DinnerFork83 Drawer61) (in DinnerFork83 Drawer13)) (or (in DinnerPlate102 Cupboard40) (in
      DinnerPlate102 Drawer50) (in DinnerPlate102 Drawer57) (in DinnerPlate102 Drawer61) (in
      DinnerPlate102 Dishwasher30) (in DinnerPlate102 Cupboard90) (in DinnerPlate102 Drawer13)))
    answer: ["the rest of the home stays as it is"]
  - text: please tidy the living room
    intent: tidy
    target: LivingRoom1
    goal: >-
      (and (in Book111 Shelf115) (or (in Cup114 Drawer50) (in Cup114 Drawer57) (in Cup114
      Drawer61) (in Cup114 Cupboard40) (in Cup114 Cupboard90) (in Cup114 Dishwasher30) (in Cup114
      Drawer13)))
  - text: clean up the living room except the books
    intent: tidy
    goal: >-
      (or (in Cup114 Drawer50) (in Cup114 Drawer57) (in Cup114 Drawer61) (in Cup114 Cupboard40)
      (in Cup114 Cupboard90) (in Cup114 Dishwasher30) (in Cup114 Drawer13))
    except: [Book111, Book116, Book117]
  - text: tidy up except the cups
    intent: tidy
    except: [Cup114, Cup34, Cup46, Cup67, Cup81, Cup94, Cup95]
    goal: >-
      (and (in Book111 Shelf115) (in CowsMilk-Product101 Refrigerator20) (or (in DinnerFork83
      Drawer50) (in DinnerFork83 Drawer57) (in DinnerFork83 Drawer61) (in DinnerFork83 Drawer13))
      (or (in DinnerPlate102 Cupboard40) (in DinnerPlate102 Drawer50) (in DinnerPlate102 Drawer57)
      (in DinnerPlate102 Drawer61) (in DinnerPlate102 Dishwasher30) (in DinnerPlate102 Cupboard90)
      (in DinnerPlate102 Drawer13)))
  - text: tidy up the garage
    error: true
  # ------------------------------------------------------------------ dispose
  - text: throw away all the bottles
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
    objects: [{individual: Bottle1, class: homekb:Bottle}, {individual: Bottle2}]
  - text: recycle a bottle and then a can
    map: recycling
    intent: dispose
    steps: [dispose, dispose]
    goal: (then (in Bottle1 BottleBin1) (in Can1 CanBin1))
  - text: recycle the pouch
    map: recycling
    intent: dispose
    target: CanBin1
    goal: (in Pouch1 CanBin1)
    answer: [CanBin1 also takes pouches]
  - text: put the mug away
    map: recycling
    intent: put-away
    goal: (in Mug1 Cupboard1)
    answer: ["I'll put Mug1 where it belongs, in Cupboard1."]
  - text: throw away the mug
    map: recycling
    intent: dispose
    goal: (in Mug1 SmallBin1)
    answer: [Mug1 is not waste but is usually kept in a cupboard, general bin, as you asked]
  - text: throw the bottles away
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
    answer_lacks: [also takes, not waste]
  - text: recycle the cans and then the bottles
    map: recycling
    steps: [dispose, dispose]
    goal: (then (and (in Can1 CanBin1) (in Can2 CanBin1)) (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1)))
  - text: throw away a random can
    map: recycling
    intent: dispose
    goal_one_of: [(in Can1 CanBin1), (in Can2 CanBin1)]
    answer: [at random]
  - text: pick a random can
    map: recycling
    intent: bring
    goal_one_of: [(holding Can1), (holding Can2)]
  - text: get rid of the pouch
    map: recycling
    intent: dispose
    goal: (in Pouch1 CanBin1)
    target: CanBin1
  - text: throw the can into the can bin
    map: recycling
    intent: dispose
    status: ambiguous
    goal: (in Can1 CanBin1)
    target: CanBin1
  - text: recycle everything on the left table
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Can1 CanBin1))
  - text: throw away all the cans except the one on the right table
    map: recycling
    intent: dispose
    goal: (in Can1 CanBin1)
    except: [Can2]
  - text: dispose of the bottles and the cans
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1) (in Can1 CanBin1) (in Can2 CanBin1))
  - text: throw the bottle into the small bin
    map: recycling
    intent: dispose
    status: impossible
    goal: null
    answer: [fits no bin]
  - text: don't throw the bottle
    map: recycling
    intent: none
    status: negated
    negated: dispose
    goal: null
    answer: [won't throw the bottle]
  - text: don't throw the bottle away
    intent: none
    status: negated
    negated: dispose
    goal: null
    objects: [{class: homekb:Bottle}]
  - text: never throw away the cans
    map: recycling
    intent: none
    negated: dispose
    goal: null
  - text: throw away the milk
    intent: dispose
    status: impossible
    goal: null
    answer: [no bin in this home]
  - text: throw away the dog
    map: recycling
    error: true
  # ------------------------------------------------------------------ count
  - text: count the cans
    map: recycling
    intent: count
    goal: null
    query: {count: 2}
    answer: [2 cans]
  - text: count the cups
    intent: count
    query: {count: 7}
  - text: how many cups are in the dishwasher?
    intent: count
    query: {count: 1}
    objects: [{individual: Cup34}]
  - text: how many books are there?
    intent: count
    query: {count: 3}
  - text: how many bottles are on the left table
    map: recycling
    intent: count
    query: {count: 1}
  - text: how many forks do we have
    intent: count
    query: {count: 2}
  - text: count the dogs
    error: true
  # an attribute the map does not decide: all of the kind are counted, and the answer
  # says so; a cup may be full of a drink the map does not record
  - text: how many cups are dirty?
    intent: count
    query: {count: 7}
    answer: [There are 7 cups, the map does not say which are dirty]
  - text: how many full cups are there
    intent: count
    query: {count: 7}
    answer: [There are 7 cups, the map does not say which are full]
  - text: how many cups are red
    intent: count
    query: {count: 7}
    answer: [There are 7 cups, the map records no colour for them]
  - text: how many drawers are empty?
    intent: count
    query: {count: 1}
    answer: [There is 1 empty drawer]
  # ------------------------------------------------------------------ weigh
  - text: weigh the pouch
    map: recycling
    intent: weigh
    goal: (holding Pouch1)
    objects: [{individual: Pouch1, class: homekb:Pouch}]
  - text: how heavy is the milk?
    intent: weigh
    goal: (holding CowsMilk-Product101)
  - text: how much does the cereal weigh
    intent: weigh
    goal: (holding BreakfastCereal45)
  - text: what's the pouch's weight?
    map: recycling
    intent: weigh
    goal: (holding Pouch1)
  # "tell me" is polite: "the pouch's weight" is the question
  - text: tell me the pouch's weight
    map: recycling
    intent: weigh
    goal: (holding Pouch1)
  - text: tell me the weight of the pouch
    map: recycling
    intent: weigh
    goal: (holding Pouch1)
  # ------------------------------------------------------------------ queries
  - text: what is in the fridge?
    intent: query
    goal: null
    target: Refrigerator20
    answer: [Butter26, Cheese25, Yogurt27]
  - text: what's on the kitchen table
    intent: query
    answer: [CowsMilk-Product101, DinnerPlate102]
  # "how much": the things are counted, and the answer says the map has no amounts
  - text: how much milk is there?
    intent: count
    goal: null
    query: {count: 1}
    answer: [CowsMilk-Product101, not how much is in each]
  - text: how much cheese is left
    intent: count
    query: {count: 1}
    answer: [Cheese25]
  - text: how much milk is in the fridge
    intent: count
    query: {count: 0}
    answer: [I see no milk in the fridge]
  # the robot itself: where requests are planned from (the demo home's start)
  - text: where are you?
    intent: query
    goal: null
    query: {robot: [5.0, 2.0]}
    answer: ["I'm at (5.00, 2.00), in the kitchen (Kitchen1)"]
  - text: robot, where is the robot
    intent: query
    answer: ["I'm at (5.00, 2.00)"]
  # a yes-or-no question in a statement's order: "check if ...", "see whether ..."
  - text: check if the milk is in the fridge
    intent: query
    query: {holds: false}
    answer: [on the kitchen table]
  - text: could you see whether there is a cup in the dishwasher
    intent: query
    query: {exists: true}
    answer: [Cup34]
  - text: tell me if the fridge is empty
    intent: query
    target: Refrigerator20
    query: {empty: false}
  - text: count how many cups there are
    intent: count
    query: {count: 7}
  - text: tell me how many books there are in the living room
    intent: count
    query: {count: 3}
  - text: is the oven empty?
    intent: query
    goal: null
    target: Oven70
    query: {empty: true}
    answer: ["Yes, there is nothing in or on the oven (Oven70)"]
  - text: is the fridge empty
    intent: query
    target: Refrigerator20
    query: {empty: false}
    answer: ["No: in the fridge (Refrigerator20): Butter26, Cheese25 and Yogurt27"]
  # what lies in the drawer above is not on the one below
  - text: are the drawers empty?
    intent: query
    query: {empty: false}
    answer: [Cup67, DinnerFork54, Saucer65, "Drawer57 is empty"]
  # one cupboard is labelled "cupboard", the other "wall cupboard": both are cupboards
  - text: are the cupboards empty?
    intent: query
    query: {empty: false}
    answer: ["in the cupboard (Cupboard40): BreakfastCereal45", "in the wall cupboard (Cupboard90): Cup94 and Cup95"]
  - text: what is in the cupboards
    intent: query
    answer: ["In the cupboard (Cupboard40): BreakfastCereal45, Cup46 and DinnerPlate44; in the wall cupboard (Cupboard90): Cup94 and Cup95."]
  - text: what's left in the fridge
    intent: query
    answer: ["In the fridge (Refrigerator20): Butter26, Cheese25 and Yogurt27."]
  - text: what's in the drawers?
    intent: query
    answer: ["in the cutlery drawer (Drawer50): DinnerFork54", "nothing in Drawer57"]
  - text: what is in the cupboard
    intent: query
    status: ok
    target: Cupboard40
    answer: ["In the cupboard (Cupboard40): BreakfastCereal45, Cup46 and DinnerPlate44."]
  - text: how many cupboards are there
    intent: count
    query: {count: 2}
  # "it" is the place the query was about
  - text: what is in the fridge and then put the milk in it
    intent: query
    steps: [query, put]
    goal: (in CowsMilk-Product101 Refrigerator20)
  # "it" is what can play the part: the fridge can take the cheese, the milk cannot
  - text: put the milk in the fridge and then put the cheese in it
    intent: put
    steps: [put, put]
    goal: (then (in CowsMilk-Product101 Refrigerator20) (in Cheese25 Refrigerator20))
  # "it" after a question about a place: what was found there (three things: ambiguous)
  - text: what is in the fridge and then bring it
    intent: query
    status: ambiguous
    steps: [query, bring]
    answer: ["there are 3 things it could be"]
  - text: what is in the dishwasher and then put it away
    intent: query
    steps: [query, put-away]
    answer: [Cup34 is already where it belongs]
  - text: what is on the counter and then bring them
    intent: query
    goal: (then (bring DinnerFork83) (bring Cup81))
  - text: where does the milk go and then bring me the cheese
    intent: query
    steps: [query, bring]
    goal: bring Cheese25
  # "stored" and "kept" ask where a thing goes only after "where"
  - text: bring me the stored milk
    intent: bring
    goal: bring CowsMilk-Product101
  - text: where do we keep the cereal?
    intent: query
    answer: [BreakfastCereal45 belongs in the cupboard (Cupboard40) or the wall cupboard (Cupboard90)]
  - text: where does the fridge go
    intent: query
    answer: ["The fridge (Refrigerator20) is furniture: it stays where it is"]
  - text: count the cups in the cupboard
    intent: count
    query: {count: 1}
  - text: count the cups in the cupboards
    intent: count
    query: {count: 3}
  # of two plates, the one not on the table already
  - text: move the plate to the kitchen table
    intent: put
    goal: (on DinnerPlate44 KitchenTable100)
    answer: [the nearest not there already]
  - text: put the milk on the kitchen table
    intent: put
    goal: (on CowsMilk-Product101 KitchenTable100)
    answer: [is already on the kitchen table]
  # where a thing belongs (not where it is): the storage rules, else the placement priors
  - text: where does the milk go?
    intent: query
    goal: null
    answer: ["The milk (CowsMilk-Product101) belongs in the fridge (Refrigerator20), by the ontology's storage rules (knowrob:Perishable). It is on the kitchen table (KitchenTable100) now."]
  - text: where do the books belong
    intent: query
    answer: ["Book111, Book116 and Book117 belong in the bookshelf (Shelf115)"]
  - text: where should I put the remote?
    intent: query
    answer: [belongs in a tv stand, and this home has none]
  - text: where is the yogurt usually kept
    intent: query
    answer: [belongs in the fridge (Refrigerator20), It is there now]
  - text: where should the fork go
    intent: query
    objects: [{individual: DinnerFork83}]
    answer: [the nearest one out of place]
  - text: where does a vase go
    intent: query
    answer: ["A vase belongs in the bookshelf (Shelf115), by what people say of such things (the placement priors score it"]
  - text: where does the dog belong
    intent: query
    status: unknown
    error: true
    answer: [I don't see any dogs here]
  - text: bring me the milk and is the dishwasher empty
    intent: bring
    steps: [bring, query]
    goal: bring CowsMilk-Product101
    answer: ["No: in the dishwasher (Dishwasher30): Cup34"]
  - text: please, is the dishwasher empty
    intent: query
    query: {empty: false}
  # "a drawer": whether any is
  - text: is a drawer empty?
    intent: query
    query: {empty: true}
    answer: ["Yes: Drawer57 is empty"]
  - text: are all the drawers empty
    intent: query
    query: {empty: false}
    answer: [Drawer57 is empty]
  - text: is the kitchen table empty
    intent: query
    answer: ["on the kitchen table (KitchenTable100): CowsMilk-Product101 and DinnerPlate102"]
  - text: is the milk empty
    intent: query
    status: impossible
    answer: [no place things are kept in or on]
  - text: is the dishwasher empty and then bring me the milk
    intent: query
    steps: [query, bring]
    goal: bring CowsMilk-Product101
    answer: ["No: in the dishwasher (Dishwasher30): Cup34"]
  - text: is there milk in the fridge?
    intent: query
    query: {exists: false}
    answer: ["No, I don't see any milk in the fridge: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  # a thing said with its own place is checked there; "every" and "each" ask of each
  - text: is the cheese in the fridge and the milk on the table
    intent: query
    query: {holds: true}
    answer: ["Yes: CowsMilk-Product101 is on the kitchen table (KitchenTable100) and Cheese25 is in the fridge (Refrigerator20)."]
  - text: is the cheese in the cupboard or the milk on the table
    intent: query
    query: {holds: true}
    answer: ["Yes: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: is the cheese in the cupboard and the milk on the table
    intent: query
    query: {holds: false}
    answer: ["No, not all: Cheese25 is in the fridge (Refrigerator20)"]
  - text: is the mug on the right table and the can on the left table
    map: recycling
    intent: query
    query: {holds: true}
  - text: are any of the cheese and the milk in the fridge
    intent: query
    query: {holds: true}
    answer: ["Yes: Cheese25 is in the fridge (Refrigerator20)."]
  - text: is every cup in a cupboard
    intent: query
    query: {holds: false}
  - text: is each book on the shelf
    intent: query
    query: {holds: false}
    answer: ["No, not all: Book111 is on the sofa (Sofa110)"]
  - text: which table has the milk
    intent: query
    answer: ["CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: which table has the mug
    map: recycling
    intent: query
    answer: ["Mug1 is on the right table (TableB)."]
  - text: is the butter in the fridge and the milk next to the sofa
    intent: query
    query: {holds: false}
    answer: ["No, not all: CowsMilk-Product101 is on the kitchen table (KitchenTable100)"]
  - text: is the cheese in the oven and the milk in the fridge
    intent: query
    query: {holds: false}
    answer: ["No: Cheese25 is in the fridge (Refrigerator20) and CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  # "has" of a part is no question of where things are kept; "left" may be "remaining"
  - text: which cup has a handle
    error: true
  - text: which cups are left
    error: true
  - text: bring me the milk and then the forks and then put them in the dishwasher
    intent: bring
    goal: (then (bring CowsMilk-Product101) (then (bring DinnerFork83) (bring DinnerFork54)) (and (in DinnerFork83 Dishwasher30) (in DinnerFork54 Dishwasher30)))
  - text: bring me the milk, no i mean put the milk away
    intent: put-away
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: are there more cups than zero plates
    intent: query
  # "them" after things fetched or picked in a row, each from its place: all of them
  - text: take the milk from the table and the cheese from the fridge and put them on the counter
    intent: put
    goal: (and (on CowsMilk-Product101 CounterTop80) (on Cheese25 CounterTop80))
  - text: bring me the milk and then the cheese and then put them in the fridge
    intent: bring
    goal: (then (bring CowsMilk-Product101) (bring Cheese25) (and (in CowsMilk-Product101 Refrigerator20) (in Cheese25 Refrigerator20)))
  - text: bring me the milk and then the cheese and then put it in the fridge
    intent: bring
    goal: (then (bring CowsMilk-Product101) (bring Cheese25) (in Cheese25 Refrigerator20))
  # "is the milk not in the fridge?" turns the check round; "isn't it ..." asks it
  - text: is the milk not in the fridge
    intent: query
    query: {holds: true}
    answer: ["Yes: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: is the cheese not in the fridge
    intent: query
    query: {holds: false}
    answer: ["No: Cheese25 is in the fridge (Refrigerator20)."]
  - text: isn't the milk in the fridge
    intent: query
    query: {holds: false}
    answer: ["No: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: isn't the cheese in the fridge?
    intent: query
    query: {holds: true}
    answer: ["Yes: Cheese25 is in the fridge (Refrigerator20)."]
  # "besides" in a question: what else is there
  - text: is there anything on the sofa besides the book
    intent: query
    query: {exists: false}
    answer: ["No, only Book111."]
  - text: is there anything on the counter except the cup
    intent: query
    query: {exists: true}
    answer: ["Yes: DinnerFork83 on the counter (CounterTop80)."]
  # "the table" of two: the nearest, and the answer says which
  - text: clear the table
    intent: put-away
    answer: ["there are 2 tables: the coffee table (CoffeeTable112) and the kitchen table (KitchenTable100); I took the coffee table (CoffeeTable112), the nearest to me"]
  # "are there more X than Y": both counted, compared
  - text: are there more plates than cups
    intent: query
    query: {holds: false, counts: [2, 7]}
    answer: ["No: there are 2 plates: DinnerPlate102 and DinnerPlate44; there are 7 cups"]
  - text: how many more cups than plates are there
    intent: query
    query: {difference: 5, counts: [7, 2]}
    answer: ["5 more cups than plates: there are 7 cups"]
  - text: is there anything in the oven besides the cup
    intent: query
    query: {exists: false}
    answer: ["No, I don't see anything in the oven."]
  - text: which 100 cups are closest to the sofa
    intent: query
    answer: ["There are only 7, nearest first: Cup114 is on the coffee table (CoffeeTable112), 1.23 m"]
  - text: do we have fewer books than cups
    intent: query
    query: {holds: true, counts: [3, 7]}
  - text: are there more cups than plates in the kitchen
    intent: query
    query: {holds: true, counts: [6, 2]}
    answer: ["there are 6 cups in the kitchen", "there are 2 plates in the kitchen"]
  - text: are there more cans than bottles
    map: recycling
    intent: query
    query: {holds: false, counts: [2, 2]}
  # a head that names no kind ("items", "things", "products") is what the nouns in front
  # name; food is all food unless it is to eat
  - text: how many food items are there
    intent: count
    answer: ["There are 5 food items: CowsMilk-Product101, BreakfastCereal45, Yogurt27, Butter26 and Cheese25."]
  - text: count the dairy products
    intent: count
    answer: ["There are 4 dairy products"]
  - text: count the kitchen items
    intent: count
    answer: ["There are 16 kitchen items"]
  - text: put the food away
    intent: put-away
    goal: (in CowsMilk-Product101 Refrigerator20)
  # taking back what was just said, and fillers
  - text: bring me the cheese, no wait, the butter
    intent: bring
    goal: bring Butter26
  - text: put the milk in the fridge, no wait, in the cupboard
    intent: put
    goal: (in CowsMilk-Product101 Cupboard40)
  - text: bring me the cheese, no wait, put the milk away
    intent: put-away
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: bring me the cheese, no, the butter
    intent: bring
    goal: bring Butter26
  - text: bring me two cups, no wait, three cups
    intent: bring
    goal: (then (bring Cup114) (bring Cup46) (bring Cup81))
  # the cup or the dishwasher? a plate is a thing (no place to put things in): the cup
  - text: put the cup in the dishwasher, no wait, the plate
    intent: put
    goal: (in DinnerPlate102 Dishwasher30)
  # the fridge is furniture: the place
  - text: put the milk in the cupboard, sorry, I mean the fridge
    intent: put
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: where is the cup on the table, no wait, the counter
    intent: find
    goal: find Cup81 within CounterTop80
  - text: is the milk in the fridge, no wait, the cheese
    intent: query
    answer: ["Yes: Cheese25 is in the fridge"]
  - text: how many cups are in the cupboard, sorry, I mean the dishwasher
    intent: count
    answer: ["There is 1 cup in the dishwasher: Cup34."]
  # the cup on the left or the drawer on the left: both can be done, not guessed
  - text: put the cup in the drawer, no wait, the one on the left
    error: true
    answer: ["I could not tell what 'no wait' takes back"]
  # a side said after the noun is a position word before it
  - text: put the cup in the drawer on the left
    intent: put
    goal: (in Cup114 Drawer13)
  - text: what is in the drawer on the left
    intent: query
    answer: ["In the tall pull-out (Drawer13): Cup67."]
  - text: bring me the book on the right
    intent: bring
    goal: bring Book116
  # a third place of the same things, or one with another relation
  - text: bring me the cups from the coffee table and the counter and the dishwasher
    goal: (then (bring Cup114) (then (bring Cup81) (bring Cup34)))
  - text: bring me the cups on the coffee table, the counter and the dishwasher
    goal: (then (bring Cup114) (bring Cup81) (bring Cup34))
  - text: bring me the cups on the coffee table and in the dishwasher
    goal: (then (bring Cup114) (bring Cup34))
  - text: bring me the cups on the coffee table and those in the dishwasher
    goal: (then (bring Cup114) (bring Cup34))
  - text: put the cups from the coffee table, the counter and the dishwasher in the wall cupboard
    goal: (and (in Cup114 Cupboard90) (in Cup81 Cupboard90) (in Cup34 Cupboard90))
  - text: put the cup in the drawer on the left side
    goal: (in Cup114 Drawer13)
  # "there" with no place named before it: said so, nothing guessed
  - text: put the fork there
    error: true
    answer: ["I don't know where 'there' is: no place was named before it"]
  - text: take the cup from there
    error: true
    answer: ["I don't know where 'there' is: no place was named before it"]
  # the place a thing was brought from is a place named before
  - text: bring me the cup from the counter and put the fork there
    goal: (then (bring Cup81) (on DinnerFork54 CounterTop80))
  - text: put the cup on the counter, then take the fork from there
    goal: (then (on Cup114 CounterTop80) (holding DinnerFork83))
  - text: what is in the fridge and bring me the cheese from it
    steps: [query, bring]
    goal: bring Cheese25
  # places of one thing with two relations, joined by "or"
  - text: is there a cup in front of the sofa or in the dishwasher
    intent: query
    query: {exists: true}
    answer: ["Yes: Cup114 on the coffee table (CoffeeTable112) and Cup34 in the dishwasher (Dishwasher30)."]
  - text: is there a cup on the coffee table or in front of the sofa
    intent: query
    answer: ["Yes: Cup114 on the coffee table (CoffeeTable112)."]
  - text: is there any milk in the fridge or on the table
    intent: query
    answer: ["Yes: CowsMilk-Product101 on the kitchen table (KitchenTable100)."]
  # "the drawer" opened to take out the fork: the drawer the fork is in, and the fork
  # taken from the drawer opened (not any drawer with a fork: "open the top drawer and
  # take out the cup" finds none)
  - text: open the drawer and take out the fork
    steps: [none, bring]
    goal: (holding DinnerFork54)
  # corrections said as "no sorry", "sorry", "actually no"
  - text: get me the cheese, no sorry, the yogurt
    goal: bring Yogurt27
  - text: get me the cheese, sorry, the yogurt
    goal: bring Yogurt27
  - text: put the plate in the fridge, actually no, in the cupboard
    goal: (in DinnerPlate102 Cupboard40)
  # fillers and words written short
  - text: how many cups do we have altogether?
    intent: count
    answer: ["There are 7 cups: "]
  - text: how many cups are there in total?
    intent: count
    answer: ["There are 7 cups: "]
  - text: pls bring me the butter
    goal: bring Butter26
  - text: um, so, like, could you maybe find the saucer?
    intent: find
    goal: find Saucer65
  - text: sorry, could you bring me the milk
    goal: bring CowsMilk-Product101
  - text: I'd like the cheese
    goal: bring Cheese25
  # a verb after "but"
  - text: don't throw the mug away, but bin the pouch
    map: recycling
    steps: [none, dispose]
    goal: (in Pouch1 CanBin1)
  # "one" of a place: the place's noun said before
  - text: recycle the can on the left table and then the bottle on the right one
    map: recycling
    goal: (then (in Can1 CanBin1) (in Bottle2 BottleBin1))
  - text: put the cup in the drawer and the fork in the top one
    goal: (then (in Cup114 Drawer50) (in DinnerFork83 Drawer50))
  # a statement before the request: said back, not acted on
  - text: my hands are full, can you put the milk in the fridge
    goal: (in CowsMilk-Product101 Refrigerator20)
    answer: ["(I took 'my hands are full' as said to me, not as a request)"]
  - text: it is late, bring me the milk and then put the cup in the dishwasher
    goal: (then (bring CowsMilk-Product101) (in Cup114 Dishwasher30))
  # a first part that is no statement is not dropped; its verb is one homekb lacks
  - text: feed the cat, then bring me the milk
    error: true
    answer: ["I don't know how to feed (in 'feed the cat, then bring me the milk'): I can bring, find",
             "(The rest, 'bring me the milk', reads as a request: ask for it on its own.)"]
  - text: feed the cat and the dog
    error: true
    answer: ["I don't know how to feed (in 'feed the cat and the dog'): I can bring, find"]
    answer_lacks: ["The rest"]
  # where a put's thing goes, said as a side, stays where it goes (refused, not the
  # left plate put in the dishwasher)
  - text: put the cup in the dishwasher and the plate on the left
    error: true
    answer: ["I see 2 plates, but none is on the left."]
  - text: put the cup on the left
    error: true
  # a thing said without a determiner is taken back as well
  - text: put milk in the fridge, no wait, the cheese
    goal: (in Cheese25 Refrigerator20)
  # the thing's own place stays with what is said instead, when it is there
  - text: put everything on the table in the dishwasher, no wait, the cups
    goal: (in Cup114 Dishwasher30)
  - text: where is the cup on the table, no wait, the plate
    goal: find DinnerPlate102 within KitchenTable100
  - text: put the cup in the drawer on the left, no wait, the fork
    goal: (in DinnerFork83 Drawer13)
  # more things counted are no other place (not read rather than misread)
  - text: how many cups are in the cupboard and the plates
    error: true
    answer: ["I could not read a request"]
  - text: i want you to put the fork there
    error: true
    answer: ["I don't know where 'there' is: no place was named before it"]
  - text: count the cups on the table and in the cupboard
    intent: count
    answer: ["there is 1 cup in the cupboard: Cup46"]
  - text: recycle the can on the left
    map: recycling
    goal: (in Can1 CanBin1)
  - text: what is on the table and in the fridge
    steps: [query, query]
    answer: ["2. In the fridge (Refrigerator20): Butter26, Cheese25 and Yogurt27."]
  - text: how many cups are on the coffee table and in the cupboard
    steps: [count, count]
    answer: ["1. There is 1 cup on the coffee table: Cup114. 2. There is 1 cup in the cupboard: Cup46."]
  - text: bring me the milk, sorry, please
    goal: bring CowsMilk-Product101
  - text: put the cups on the coffee table in the dishwasher one by one
    goal: (in Cup114 Dishwasher30)
  # a point of a recorded trajectory is no place to put things
  - text: put the cup on the point
    error: true
    answer: ["There is no point here"]
  - text: bring me the milk and no cups
    intent: bring
    goal: bring CowsMilk-Product101
    answer: ["(no cups, as you said)"]
  - text: are there zero cups on the sofa
    intent: query
    query: {none: true}
  - text: actually, bring me the butter
    intent: bring
    goal: bring Butter26
  - text: um, where is the remote
    intent: find
    goal: find RemoteControl113
  # two fetches, each from its place, the verb said once
  - text: bring me the cheese from the fridge and the milk from the table
    intent: bring
    goal: (then (bring Cheese25) (bring CowsMilk-Product101))
  - text: get the book from the sofa and the remote from the coffee table
    intent: bring
    goal: (then (bring Book111) (bring RemoteControl113))
  - text: bring me the yogurt from the fridge and the milk
    intent: bring
    goal: (then (bring Yogurt27) (bring CowsMilk-Product101))
  # "them" after two things named is both of them
  - text: bring me the milk and the cheese and then put them in the fridge
    intent: bring
    goal: (then (then (bring CowsMilk-Product101) (bring Cheese25)) (and (in CowsMilk-Product101 Refrigerator20) (in Cheese25 Refrigerator20)))
  - text: bring me the cheese and the butter and then put them back where you found them
    intent: bring
    goal: (then (then (bring Cheese25) (bring Butter26)) (and (in Butter26 Refrigerator20) (in Cheese25 Refrigerator20)))
  - text: find the milk and the remote and bring them to me
    intent: find
    goal: (then (then (find CowsMilk-Product101) (find RemoteControl113)) (then (bring RemoteControl113) (bring CowsMilk-Product101)))
  # "no cups", "zero cups": nothing to do
  - text: bring me no cups
    error: true
    answer: ["You asked for no cups: there is nothing to do."]
  - text: bring me zero forks
    error: true
    answer: ["You asked for 0 forks: there is nothing to do."]
  # a check asks of each thing named ("and"), of any ("or", "any of"); a number counts
  - text: are the cheese and the milk in the fridge
    intent: query
    query: {holds: false}
    answer: ["No, not all: CowsMilk-Product101 is on the kitchen table (KitchenTable100) and Cheese25 is in the fridge (Refrigerator20)."]
  - text: are the cheese and the butter in the fridge
    intent: query
    query: {holds: true}
    answer: ["Yes: Cheese25 is in the fridge (Refrigerator20) and Butter26 is in the fridge (Refrigerator20)."]
  - text: are the cup, the fork and the plate on the counter
    intent: query
    query: {holds: false}
    answer: ["No, not all: DinnerPlate102 is on the kitchen table (KitchenTable100)"]
  - text: is the remote or the book on the sofa
    intent: query
    query: {holds: true}
    answer: ["Yes: Book111 is on the sofa (Sofa110)."]
  - text: are any of the cups on the counter
    intent: query
    query: {holds: true}
    answer: ["Yes: Cup81 is on the counter (CounterTop80)."]
  - text: is the mug or the can on the left table
    map: recycling
    intent: query
    query: {holds: true}
    answer: ["Yes: Can1 is on the left table (TableA)."]
  - text: are there two cups on the counter
    intent: query
    query: {exists: false}
    answer: ["No, I see only 1 cup on the counter: Cup81."]
  - text: are there two cups in the wall cupboard
    intent: query
    query: {exists: true}
    answer: ["Yes: Cup95 in the wall cupboard (Cupboard90) and Cup94 in the wall cupboard (Cupboard90)."]
  - text: is there more than one book on the shelf
    intent: query
    query: {exists: true}
    answer: ["Yes: Book116 in the bookshelf (Shelf115) and Book117 in the bookshelf (Shelf115)."]
  - text: are there at least 8 cups
    intent: query
    query: {exists: false}
    answer: ["No, I see only 7 cups here"]
  - text: is there more than one milk
    intent: query
    query: {exists: false}
    answer: ["No, I see only 1 milk here: CowsMilk-Product101."]
  - text: are there two bottles on the right table
    map: recycling
    intent: query
    query: {exists: false}
    answer: ["No, I see only 1 bottle on the right table: Bottle2."]
  # the place is said of each thing named; yes only when each is there
  - text: is there milk and cheese in the fridge
    intent: query
    query: {exists: false}
    objects: [{class: knowrob:Milk}, {individual: Cheese25}]
    answer: ["Not all: Cheese25 is in the fridge (Refrigerator20), but I don't see any milk in the fridge: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: do we have butter and cheese in the fridge
    intent: query
    query: {exists: true}
    answer: ["Yes: Butter26 in the fridge (Refrigerator20) and Cheese25 in the fridge (Refrigerator20)."]
  - text: is there milk on the kitchen table and cheese in the fridge
    intent: query
    query: {exists: true}
    answer: ["Yes: CowsMilk-Product101 on the kitchen table (KitchenTable100) and Cheese25 in the fridge"]
  - text: is there any milk here
    intent: query
    query: {exists: true}
    answer: ["Yes: CowsMilk-Product101 on the kitchen table (KitchenTable100)."]
  - text: how many books are there here
    intent: count
    answer: ["There are 3 books"]
  # a guess at an unknown word is no reason to name things that are not it
  - text: is there cake in the fridge
    error: true
    answer: ["I don't see any cakes here (the nearest thing I know is food"]
  - text: is there no milk and no cake in the fridge
    error: true
    answer: ["I don't see any cakes here"]
  - text: is there a cup in the dishwasher?
    intent: query
    query: {exists: true}
    answer: [Cup34]
  - text: is the cup in the drawer?
    intent: query
    query: {holds: true}
    target: Drawer13
  # "the books" asks of each of them: one is on the sofa ("are books on the shelf": any)
  - text: are the books on the shelf?
    intent: query
    query: {holds: false}
    answer: ["No, not all: Book111 is on the sofa (Sofa110), Book116 is in the bookshelf"]
  - text: are books on the shelf?
    intent: query
    query: {holds: true}
  - text: is the fork in a drawer
    intent: query
    query: {holds: true}
    answer: ["Yes: DinnerFork54 is in the cutlery drawer (Drawer50)."]
  - text: which drawer is the fork in
    intent: query
    query: {holds: true}
    answer: ["DinnerFork54 is in the cutlery drawer (Drawer50)."]
  - text: which drawers are the forks in
    intent: query
    query: {holds: false}
    answer: ["DinnerFork54 is in the cutlery drawer (Drawer50) and DinnerFork83 is on the counter"]
  - text: which drawer has the saucer in it
    intent: query
    query: {holds: true}
    answer: ["Saucer65 is in Drawer61."]
  - text: which drawers have something in them
    intent: query
    query: {not_empty: true}
    answer: ["In the tall pull-out (Drawer13): Cup67; in the cutlery drawer (Drawer50): DinnerFork54; in Drawer61: Saucer65."]
  - text: which drawers have nothing in them
    intent: query
    query: {empty: true}
    answer: ["Drawer57 is empty"]
  - text: which drawers have something in them
    intent: query
    query: {not_empty: true}
    answer: ["In the tall pull-out (Drawer13): Cup67; in the cutlery drawer (Drawer50): DinnerFork54; in Drawer61: Saucer65."]
  # "which drawer has the forks", "in which drawer is the fork": where they are
  - text: which cupboard has the cereal
    intent: query
    answer: ["BreakfastCereal45 is in the cupboard (Cupboard40)."]
  - text: which of the drawers contains the saucer
    intent: query
    answer: ["Saucer65 is in Drawer61."]
  - text: which of the tables has the milk on it
    intent: query
    answer: ["CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: in which drawer is the fork
    intent: query
    answer: ["DinnerFork54 is in the cutlery drawer (Drawer50)."]
  - text: which cupboard is the milk in?
    intent: query
    query: {holds: false}
    answer: ["No cupboard has it: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: does the fridge contain cheese
    intent: query
    query: {holds: true}
  - text: does the fridge contain milk
    intent: query
    query: {holds: false}
    answer: ["No: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  # "no" asks the other way round
  - text: does the fridge contain no cheese
    intent: query
    query: {holds: false}
    answer: ["No: Cheese25 is in the fridge (Refrigerator20)."]
  - text: is there no milk in the fridge
    intent: query
    query: {exists: false, none: true}
    answer: ["Yes: I don't see any milk in the fridge."]
  # "no milk or cheese" is neither of them, not a choice
  - text: is there no milk or cheese in the fridge
    intent: query
    query: {exists: false, none: false}
    answer: ["No: Cheese25 in the fridge (Refrigerator20)."]
  - text: is there neither milk nor cheese on the table
    intent: query
    query: {none: false}
    answer: ["No: CowsMilk-Product101 on the kitchen table (KitchenTable100)."]
  - text: is there neither butter nor yogurt on the counter
    intent: query
    query: {none: true}
    answer: ["Yes: I don't see any butter or yogurt on the counter."]
  - text: is there no milk or yogurt on the kitchen table
    intent: query
    query: {none: false}
    answer: ["No: CowsMilk-Product101 on the kitchen table (KitchenTable100)."]
  - text: does the fridge have no cheese in it
    intent: query
    query: {holds: false}
    answer: ["No: Cheese25 is in the fridge (Refrigerator20)."]
  - text: is there nothing in the fridge
    intent: query
    query: {empty: false}
    answer: ["No: in the fridge (Refrigerator20): Butter26, Cheese25 and Yogurt27."]
  - text: does Drawer57 have nothing in it
    intent: query
    query: {empty: true}
    answer: ["Yes, there is nothing in or on Drawer57."]
  - text: is nothing on the sofa
    intent: query
    query: {none: false}
    answer: ["No: Book111 on the sofa (Sofa110)."]
  - text: is there no butter in the fridge
    intent: query
    query: {exists: true, none: false}
    answer: ["No: Butter26 in the fridge (Refrigerator20)."]
  - text: does the fridge contain no milk
    intent: query
    query: {holds: true}
    answer: ["Yes: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  # "have ... in it" is "contain"
  - text: does the fridge have cheese in it
    intent: query
    query: {holds: true}
    answer: ["Yes: Cheese25 is in the fridge (Refrigerator20)."]
  - text: does the fridge have milk in it?
    intent: query
    query: {holds: false}
    answer: ["No: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: does the cupboard have any cups inside
    intent: query
    query: {holds: true}
    answer: ["Yes: Cup46 is in the cupboard (Cupboard40)."]
  - text: is the milk in the fridge?
    intent: query
    query: {holds: false}
    answer: [on the kitchen table]
  - text: is my phone in the living room?
    intent: query
    query: {holds: false}
    answer: [don't see any phone]
  - text: do we have any yogurt?
    intent: query
    query: {exists: true}
  # ------------------------------------------------------------------ sequences, polite forms
  - text: please put the milk in the fridge and then bring me the cheese
    steps: [put, bring]
    goal: (then (in CowsMilk-Product101 Refrigerator20) (bring Cheese25))
  - text: robot, find the remote, then bring it to me
    steps: [find, bring]
    goal: (then (find RemoteControl113) (bring RemoteControl113))
  - text: put the fork on the counter in the cutlery drawer, then tidy up the living room
    steps: [put, tidy]
  - text: put the cereal in the cupboard and the milk in the fridge
    steps: [put, put]
    goal: (then (in BreakfastCereal45 Cupboard40) (in CowsMilk-Product101 Refrigerator20))
  - text: put the milk in the fridge please and thank you
    intent: put
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: take the cup from the coffee table to the dishwasher
    intent: put
    goal: (in Cup114 Dishwasher30)
  # furniture does not move: where it is comes from the map, nothing to search
  - text: where is the dishwasher
    intent: find
    goal: null
    answer: [in the kitchen]
  - text: count the drawers
    intent: count
    query: {count: 4}
  - text: is there a dishwasher?
    intent: query
    query: {exists: true}
  - text: how many things are on the counter
    intent: count
    query: {count: 2}
    answer: [2 things on the counter]
  - text: thank you very much
    intent: none
    goal: null
    answer: [You're welcome]
  - text: what can you do?
    intent: none
    goal: null
    answer: [I can bring or find things]
  - text: thanks, and then bring me the milk
    intent: bring
    goal: bring CowsMilk-Product101
  - text: help me tidy up the living room
    intent: tidy
    goal: (and (in Book111 Shelf115) (or (in Cup114 Drawer50) (in Cup114 Drawer57) (in Cup114 Drawer61) (in Cup114 Cupboard40) (in Cup114 Cupboard90) (in Cup114 Dishwasher30) (in Cup114 Drawer13)))
  # an order said in words: "first" where a step starts, "finally" before the last
  - text: first put the milk in the fridge, then bring me the cheese
    steps: [put, bring]
    goal: (then (in CowsMilk-Product101 Refrigerator20) (bring Cheese25))
  - text: first of all bring me the milk and finally put the cup in the dishwasher
    steps: [bring, put]
    goal: (then (bring CowsMilk-Product101) (in Cup114 Dishwasher30))
  - text: start by putting the milk away, then tidy up
    steps: [put-away, tidy]
    goal: (then (in CowsMilk-Product101 Refrigerator20) tidy)
  # "after" and "before" between two steps: they come out in the order of doing them
  - text: after you bring me the milk, put the cup on the counter in the dishwasher
    steps: [bring, put]
    goal: (then (bring CowsMilk-Product101) (in Cup81 Dishwasher30))
  - text: put the cup on the counter in the dishwasher after you bring me the milk
    steps: [bring, put]
    goal: (then (bring CowsMilk-Product101) (in Cup81 Dishwasher30))
  - text: before you put the milk in the fridge, bring me the cheese
    steps: [bring, put]
    goal: (then (bring Cheese25) (in CowsMilk-Product101 Refrigerator20))
  - text: bring me the cheese before you put the milk in the fridge
    steps: [bring, put]
    goal: (then (bring Cheese25) (in CowsMilk-Product101 Refrigerator20))
  - text: once you have put the milk away, bring me the cheese
    steps: [put-away, bring]
    goal: (then (in CowsMilk-Product101 Refrigerator20) (bring Cheese25))
  # only the clauses next to "after" move; alone, the "after" clause is the request
  - text: bring me the milk, then after you put the cup on the counter away, tidy up
    steps: [bring, put-away, tidy]
  - text: put the cup on the counter away after you bring me the milk, and then tidy up
    steps: [bring, put-away, tidy]
  - text: after you bring me the milk
    intent: bring
    goal: bring CowsMilk-Product101
  - text: bring me the milk once you get a chance
    intent: bring
    goal: bring CowsMilk-Product101
  # before a noun, "after" is an open word as it was
  - text: bring me the milk after dinner
    intent: bring
    error: true
  # "still" asks whether it is there now; "when you get a chance" is polite
  - text: is the milk still on the kitchen table
    intent: query
    answer: ["Yes: CowsMilk-Product101 is on the kitchen table"]
  - text: once you are done with that, bring me the cheese
    intent: bring
    goal: bring Cheese25
  - text: can you put the milk in the fridge when you get a chance
    intent: put
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: show me where the cereal is
    intent: find
    goal: find BreakfastCereal45
  # a statement before a request names what its "it" is
  - text: the cup on the coffee table is dirty, put it in the dishwasher
    intent: put
    goal: (in Cup114 Dishwasher30)
  - text: I left my book on the sofa, can you put it on the bookshelf
    intent: put
    goal: (in Book111 Shelf115)
  - text: there is a cup on the counter, put it in the dishwasher
    intent: put
    goal: (in Cup81 Dishwasher30)
  - text: the milk is on the kitchen table. please put it in the fridge
    intent: put
    goal: (in CowsMilk-Product101 Refrigerator20)
  # a statement the request does not refer to is said back as not acted on
  - text: the milk is on the table, bring me the cheese
    goal: bring Cheese25
    answer: ["(I took 'the milk is on the table' as said to me, not as a request)"]
  # an "it" after a noun of the request is not the statement's
  - text: the fridge is full, put the milk on the table and bring it to me
    goal: (then (on CowsMilk-Product101 KitchenTable100) (bring CowsMilk-Product101))
  - text: which of the cups is on the counter
    intent: query
    answer: ["Cup81 is on the counter (CounterTop80)."]
  # "which X does Y go in" asks where Y belongs; "which X is on Y" names them
  - text: which bin does the can on the left table go in
    map: recycling
    intent: query
    goal: null
    answer: ["Can1 belongs in CanBin1"]
  - text: which drawer are the forks kept in
    intent: query
    answer: [belong in the cutlery drawer (Drawer50)]
  - text: which bottle is on the left table
    map: recycling
    intent: query
    answer: ["Bottle1 is on the left table (TableA)."]
  # "which X is (not) on Y" names them, no yes or no; "what is not in Y", the others
  - text: which cup is in the dishwasher
    intent: query
    answer: ["Cup34 is in the dishwasher (Dishwasher30)."]
    answer_lacks: ["Yes"]
  - text: which cup is in the oven
    intent: query
    answer: ["None, I don't see any cup in the oven"]
  - text: which cups are not in the cupboard
    intent: query
    query: {exists: true}
    answer: ["Cup114 is on the coffee table (CoffeeTable112)", "Cup81 is on the counter
        (CounterTop80)", "Cup95 and Cup94 are in the wall cupboard (Cupboard90)",
      "Cup34 is in the dishwasher (Dishwasher30)", "Cup67 is in the tall pull-out (Drawer13)"]
    answer_lacks: [Cup46, "Yes"]
  - text: are there cups not in the cupboard
    intent: query
    answer: ["Yes: ", "Cup81 is on the counter (CounterTop80)"]
    answer_lacks: [Cup46]
  - text: which books are not on the shelf
    intent: query
    answer: ["Book111 is on the sofa (Sofa110)."]
    answer_lacks: [Book116, Book117]
  - text: which plates are not in the cupboard
    intent: query
    answer: ["DinnerPlate102 is on the kitchen table (KitchenTable100)."]
    answer_lacks: [DinnerPlate44]
  - text: which cups are not in the kitchen
    intent: query
    answer: ["Cup114 is on the coffee table (CoffeeTable112)."]
  - text: what is not in the fridge
    intent: query
    answer: ["CowsMilk-Product101 and DinnerPlate102 are on the kitchen table", "Book111 is on
        the sofa"]
    answer_lacks: [Cheese25, Butter26, Yogurt27]
  - text: is there milk not in the fridge
    intent: query
    answer: ["Yes: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: is there cheese not in the fridge
    intent: query
    query: {exists: false}
    answer: ["No: Cheese25 is in the fridge (Refrigerator20)."]
  # "on" a fridge, a dishwasher: on top of it, not in it
  - text: is there anything on the fridge
    intent: query
    query: {exists: false}
    answer: ["No, I don't see anything on the fridge."]
  - text: what is on the fridge
    intent: query
    answer: ["There is nothing on the fridge (Refrigerator20)."]
  - text: is there nothing on the fridge
    intent: query
    query: {none: true}
    answer: ["Yes: I see nothing on the fridge."]
  - text: is there nothing on the kitchen table
    intent: query
    query: {none: false}
    answer: ["No: CowsMilk-Product101 on the kitchen table (KitchenTable100)"]
  - text: is there nothing on the sofa except the book
    intent: query
    answer: ["Yes, only Book111."]
  - text: is there nothing on the counter except the fork
    intent: query
    answer: ["No: Cup81 on the counter (CounterTop80)."]
  - text: is there nothing in the fridge
    intent: query
    answer: ["No: in the fridge (Refrigerator20): Butter26, Cheese25 and Yogurt27."]
  # "or" between places: which of them
  - text: is the yogurt in the fridge or in the cupboard
    intent: query
    query: {holds: true}
    answer: ["In the fridge: Yogurt27 is in the fridge (Refrigerator20)."]
  - text: is the milk on the table or in the fridge
    intent: query
    answer: ["On the table: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: is the milk in the fridge or the cupboard
    intent: query
    query: {holds: false}
    answer: ["Neither: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: are the cups in the cupboard or in the dishwasher
    intent: query
    answer: ["In the cupboard and in the dishwasher, not all: Cup46 is in the cupboard
        (Cupboard40); Cup34 is in the dishwasher (Dishwasher30); "]
  - text: is the cheese in the fridge or in the garage
    intent: query
    answer: ["In the fridge: Cheese25", "I don't know any garage here"]
  - text: is the yogurt in the fridge or not
    intent: query
    answer: ["Yes: Yogurt27 is in the fridge (Refrigerator20)."]
  - text: bring me the milk or not
    error: true
    answer: ["I could not read a request in 'bring me the milk or not'"]
  # ordinals: counted from an end ("from the top" of a stack of drawers by default)
  - text: what is in the middle drawer
    intent: query
    answer: ["There is nothing in Drawer57."]
  - text: what is in the second drawer from the top
    intent: query
    target: Drawer57
  - text: what is in the third drawer
    intent: query
    answer: ["In Drawer61: Saucer65."]
  - text: what is in the last drawer
    intent: query
    target: Drawer61
  - text: take the saucer out of the first drawer from the bottom
    intent: bring
    goal: (holding Saucer65)
  - text: put the fork on the counter in the middle drawer
    intent: put
    goal: (in DinnerFork83 Drawer57)
  - text: what is in the fifth drawer
    error: true
    answer: ["I don't know any fifth drawer here."]
  - text: bring me the middle cup
    intent: bring
    answer: ["the map does not say which is middle"]
  - text: bring me the second cup on the coffee table
    error: true
    answer: ["I see only 1 cup on the coffee table: Cup114."]
  - text: bring me the third book on the shelf
    error: true
    answer: ["I see only 2 books on the shelf: Book116 and Book117."]
  # "it" in a request that takes back the one before is what that one named
  - text: bring me the milk, no wait, put it in the fridge
    intent: put
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: put the cup on the coffee table on the counter, no wait, put it in the dishwasher
    intent: put
    goal: (in Cup114 Dishwasher30)
    answer_lacks: ["there are 7 cups"]
  - text: bring me the cup on the counter, no wait, put it in the dishwasher
    intent: put
    goal: (in Cup81 Dishwasher30)
  # a tie of distance is said as one
  - text: recycle the bottle closest to the bin
    map: recycling
    intent: dispose
    answer: ["there are 2 bottles as close to the bin as each other: Bottle1 on the left
        table (TableA) and Bottle2 on the right table (TableB)"]
  # what is in a drawer is not on the drawer under it; nothing on a place is nothing to do
  - text: what is on the middle drawer
    intent: query
    answer: ["There is nothing on Drawer57."]
  - text: is there anything on the middle drawer
    intent: query
    query: {exists: false}
  - text: empty the oven
    intent: put-away
    goal: null
    answer: ["There is nothing in or on the oven."]
  - text: bring me everything on the fridge
    intent: bring
    goal: null
    answer: ["There is nothing on the fridge."]
  - text: is anything on the oven
    intent: query
    answer: ["No, I don't see anything on the oven."]
  - text: is something on the sofa
    intent: query
    answer: ["Yes: Book111 on the sofa (Sofa110)."]
  - text: which yogurt is not in the fridge
    intent: query
    answer: ["None: Yogurt27 is in the fridge (Refrigerator20)."]
  # "or" between places, said with one noun
  - text: is the saucer in the middle drawer or the bottom one
    intent: query
    answer: ["In the bottom drawer: Saucer65 is in Drawer61."]
  - text: is the saucer in the second or the third drawer
    intent: query
    answer: ["In the third drawer: Saucer65 is in Drawer61."]
  - text: is there anything on the oven or the dishwasher
    intent: query
    query: {exists: false}
    answer: ["No, I don't see anything on the oven or on the dishwasher."]
  - text: is there a cup in the oven or the dishwasher
    intent: query
    answer: ["Yes: Cup34 in the dishwasher (Dishwasher30)."]
  - text: what is in the penultimate drawer
    intent: query
    target: Drawer57
  - text: what is in the middle cupboard
    error: true
    answer: ["I don't know any middle cupboard here."]
  - text: find the fourth drawer in the kitchen
    error: true
    answer: ["I see only 3 drawers one over another in the kitchen: Drawer50, Drawer57 and
        Drawer61."]
  - text: is the fork in the top one or the bottom drawer
    intent: query
    answer: ["In the top drawer: DinnerFork54 is in the cutlery drawer (Drawer50)"]
  - text: is the milk in the fridge or the cheese
    intent: query
    answer: ["Yes: Cheese25 is in the fridge (Refrigerator20)."]
  - text: could you put the cheese on the counter, no, put it on the kitchen table
    intent: put
    goal: (on Cheese25 KitchenTable100)
  - text: what is not in its place
    intent: query
    answer: ["Book111 is on the sofa (Sofa110); it belongs in the bookshelf (Shelf115)."]
  - text: which cups are not in their place
    intent: query
    answer: ["Cup114 is on the coffee table (CoffeeTable112); it belongs in"]
    answer_lacks: [Cup46]
  - text: first take the cheese from the top, then put it in the fridge
    error: true
    answer: ["there is no top here"]
  - text: is the milk in the fridge, on the counter or on the table
    intent: query
    answer: ["On the table: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: is the cereal in the cupboard, the fridge or the oven
    intent: query
    answer: ["In the cupboard: BreakfastCereal45 is in the cupboard (Cupboard40)."]
  - text: hand over the remote
    intent: bring
    goal: bring RemoteControl113
  - text: bring me the remote, actually, put it on the sofa
    intent: put
    goal: (on RemoteControl113 Sofa110)
  - text: bring me the cheese, actually, the butter
    intent: bring
    goal: bring Butter26
  # "bring X over", "find me X", "find out ..."
  - text: would you bring the cheese over
    intent: bring
    goal: bring Cheese25
  - text: bring the milk over to me please
    intent: bring
    goal: bring CowsMilk-Product101
  - text: find me the yogurt
    intent: find
    goal: find Yogurt27
  - text: find out how much the pouch weighs
    map: recycling
    intent: weigh
    goal: (holding Pouch1)
  - text: tell me what the pouch weighs
    map: recycling
    intent: weigh
    goal: (holding Pouch1)
  - text: find out where the pouch is
    map: recycling
    intent: find
    goal: find Pouch1
  - text: find out how many cans there are
    map: recycling
    intent: count
    answer: ["There are 2 cans: Can1 and Can2."]
  - text: what should I do with the pouch
    map: recycling
    intent: query
    answer: ["Pouch1 belongs in CanBin1"]
  - text: is there anything left on the right table
    map: recycling
    intent: query
    answer: ["Yes: Mug1 on the right table (TableB)"]
  # whether a place is open, by its joints' positions
  - text: is the cupboard open?
    map: pantry
    intent: query
    goal: null
    query: {answer: true}
    answer: ["Yes: the cupboard (Cupboard1) is open."]
  - text: is the drawer closed
    map: pantry
    intent: query
    query: {answer: true}
    answer: ["Yes: the drawer (Drawer1) is closed."]
  - text: check if the cupboard is shut
    map: pantry
    intent: query
    query: {answer: false}
    answer: ["No: the cupboard (Cupboard1) is open."]
  - text: is the fridge open
    intent: query
    query: {open: [], answer: false}
    answer: ["No: the fridge (Refrigerator20) is closed."]
  - text: is the table open
    map: pantry
    intent: query
    status: impossible
    answer: ["The table (Table1) has nothing to open or close."]
  # "open or closed" asks which; "which X is open / empty" names those (or says none is)
  - text: is the cupboard open or closed
    map: pantry
    intent: query
    query: {answer: null, open: ["http://homekb.org/homes/pantry#Cupboard1"], closed: []}
    answer: ["The cupboard (Cupboard1) is open."]
  - text: are the drawers open or shut?
    intent: query
    query: {answer: null, open: []}
    answer: ["Drawer57 and Drawer61 are closed."]
  - text: which drawer is open
    intent: query
    goal: null
    query: {answer: false, open: []}
    answer: ["No drawer is open; the tall pull-out (Drawer13), the cutlery drawer (Drawer50)"]
  - text: which of the drawers are closed
    intent: query
    query: {answer: true, open: []}
    answer: ["The tall pull-out (Drawer13), the cutlery drawer (Drawer50), Drawer57 and Drawer61 are closed."]
  - text: which cupboard is open
    map: pantry
    intent: query
    query: {answer: true}
    answer: ["The cupboard (Cupboard1) is open."]
  - text: which cupboard is closed
    map: pantry
    intent: query
    query: {answer: false}
    answer: ["No cupboard is closed; the cupboard (Cupboard1) is open."]
  - text: which drawers are empty
    intent: query
    query: {empty: true}
    answer: ["Drawer57 is empty; in the tall pull-out (Drawer13): Cup67; in the cutlery drawer (Drawer50): DinnerFork54"]
  - text: which table is empty
    map: pantry
    intent: query
    query: {empty: false}
    answer: ["No table is empty; on the table (Table1): Cup1."]
  # where a thing lies ("lying", "sitting") says no more than the place after it
  - text: what's lying on the sofa
    intent: query
    answer: ["On the sofa (Sofa110): Book111"]
  - text: is the book sitting on the sofa
    intent: query
    query: {holds: true}
  - text: bring me the book lying on the sofa
    intent: bring
    goal: bring Book111
  # a pick (or a fetch not for the speaker) whose "it" the next clause puts is that put
  - text: take the cup off the coffee table and put it in the dishwasher
    intent: put
    steps: [put]
    goal: (in Cup114 Dishwasher30)
    objects: [{individual: Cup114}]
  - text: pick up the fork on the counter and put it in the cutlery drawer
    steps: [put]
    goal: (in DinnerFork83 Drawer50)
  - text: grab the milk and put it away
    intent: put-away
    steps: [put-away]
    goal: (in CowsMilk-Product101 Refrigerator20)
    answer: ["I'll put CowsMilk-Product101 where it belongs, in Refrigerator20."]
  - text: bring me the milk and then put it away
    steps: [bring, put-away]
    goal: (then (bring CowsMilk-Product101) (in CowsMilk-Product101 Refrigerator20))
  - text: pick up the milk and put the cup on the counter in the dishwasher
    steps: [bring, put]
    goal: (then (holding CowsMilk-Product101) (in Cup81 Dishwasher30))
  - text: get the milk and give it to me
    steps: [bring]
    goal: bring CowsMilk-Product101
  - text: take the can on the left table and throw it away
    map: recycling
    intent: dispose
    steps: [dispose]
    goal: (in Can1 CanBin1)
  # after "take", a place that is no direction says which one ("take X to Y" moves it)
  - text: take the cup in the dishwasher
    intent: bring
    goal: (holding Cup34)
  - text: take the cup on the counter to the kitchen table
    intent: put
    goal: (on Cup81 KitchenTable100)
  - text: can you check which drawers are open
    intent: query
    query: {answer: false, open: []}
  # "which are closed": of the drawers just named
  - text: which drawers are open and which are closed
    steps: [query, query]
    answer: ["2. The tall pull-out (Drawer13), the cutlery drawer (Drawer50), Drawer57 and Drawer61 are closed."]
  - text: which drawers are closed and which is empty
    steps: [query, query]
    answer: ["2. Drawer57 is empty; in the tall pull-out (Drawer13): Cup67"]
  # "not" turns the state round; "which are not": the other state of those just named
  - text: which drawers are not empty
    intent: query
    query: {empty: false, not_empty: true}
    answer: ["In the tall pull-out (Drawer13): Cup67; in the cutlery drawer (Drawer50): DinnerFork54; in Drawer61: Saucer65."]
  - text: is the dishwasher not empty?
    intent: query
    query: {not_empty: true}
    answer: ["Yes: in the dishwasher (Dishwasher30): Cup34."]
  - text: are the drawers not empty
    intent: query
    query: {not_empty: false}
    answer: ["No: ", "Drawer57 is empty"]
  - text: is the fridge not open
    intent: query
    query: {answer: true, open: []}
    answer: ["Yes: the fridge (Refrigerator20) is closed."]
  - text: are any drawers not empty
    intent: query
    query: {not_empty: true}
    answer: ["Yes: in the tall pull-out (Drawer13): Cup67"]
  - text: are all the drawers not empty
    intent: query
    query: {not_empty: false}
  # "any" asks whether one of them is so, "all" whether each is
  - text: are any drawers empty
    intent: query
    query: {empty: true}
    answer: ["Yes: Drawer57 is empty."]
  - text: are all the drawers closed
    intent: query
    query: {answer: true}
  # a negative question asks what the positive one does
  - text: isn't the fridge open?
    intent: query
    query: {answer: false}
    answer: ["No: the fridge (Refrigerator20) is closed."]
  - text: aren't the drawers closed
    intent: query
    query: {answer: true}
  # each of the two names only the places in its state
  - text: which drawers are empty and which are not
    steps: [query, query]
    answer: ["1. Drawer57 is empty. 2. In the tall pull-out (Drawer13): Cup67; in the cutlery drawer (Drawer50): DinnerFork54; in Drawer61: Saucer65."]
  - text: which drawers are closed and which aren't
    steps: [query, query]
    answer: ["Drawer57 and Drawer61 are closed. 2. None of them is open."]
  - text: which drawers are not empty and which are not
    steps: [query, query]
    answer: ["in Drawer61: Saucer65. 2. Drawer57 is empty."]
  - text: which drawers are open and which are closed
    steps: [query, query]
    answer: ["1. No drawer is open. 2. The tall pull-out (Drawer13), the cutlery drawer (Drawer50), Drawer57 and Drawer61 are closed."]
  - text: which drawers are open and which one is closed
    steps: [query, query]
    answer: ["1. No drawer is open. 2. The tall pull-out (Drawer13), the cutlery drawer (Drawer50), Drawer57 and Drawer61 are closed."]
  # "full" alone asks whether more fits, which the map does not say: what is in it
  - text: is the fridge full?
    intent: query
    query: {full: null, empty: false}
    answer: ["I can't tell whether more fits", "in the fridge (Refrigerator20): Butter26, Cheese25 and Yogurt27."]
  - text: are the drawers full
    intent: query
    query: {full: false}
    answer: ["No: Drawer57 is empty; for the others I can't tell where more fits"]
  - text: is a drawer full
    intent: query
    query: {full: null}
    answer: ["I can't tell where more fits", "Drawer57 is empty."]
  - text: is the dishwasher not full
    intent: query
    query: {full: null}
    answer: ["I can't tell whether more fits", "in the dishwasher (Dishwasher30): Cup34."]
  - text: is Drawer57 not full
    intent: query
    query: {full: false}
    answer: ["Yes: Drawer57 is empty."]
  - text: which drawers are full and which are not
    intent: query
    steps: [query, query]
    answer: ["1. I can't tell where more fits", "Saucer65. 2. Drawer57 is empty, so not full; for the others I can't tell"]
  - text: is Drawer57 full
    intent: query
    query: {full: false}
    answer: ["No: Drawer57 is empty."]
  - text: does the fridge have room for the milk in it
    intent: query
    query: {full: null}
    answer: ["I can't tell whether more fits"]
  - text: which drawers are full and which are empty
    steps: [query, query]
    answer: ["in Drawer61: Saucer65. 2. Drawer57 is empty."]
  - text: does the fridge have cheese in it and is the dishwasher empty
    steps: [query, query]
    answer: ["1. Yes: Cheese25 is in the fridge (Refrigerator20). 2. No: in the dishwasher (Dishwasher30): Cup34."]
  # "full" against "empty": the ones with something in them
  - text: which drawers are empty and which are full
    steps: [query, query]
    answer: ["1. Drawer57 is empty. 2. In the tall pull-out (Drawer13): Cup67; in the cutlery drawer (Drawer50): DinnerFork54; in Drawer61: Saucer65."]
  - text: what is on the table and which are not
    error: true
    answer: ["'which are not' asks the other state of the question before it, and there is none that asks whether something is empty, open or closed"]
  - text: which drawers are open or closed and which are not
    error: true
    answer: ["'open or closed' has no other"]
  # a place said as "it" with nothing named before
  - text: what is in it
    error: true
    answer: ["I don't know what 'it' means here: nothing was named before that 'it' could be."]
  - text: which are closed
    error: true
    answer: ["I don't know what 'them' means here"]
  # a put said as a statement: "X goes in Y"
  - text: the fork on the counter goes in the cutlery drawer
    intent: put
    goal: (in DinnerFork83 Drawer50)
  - text: the milk should go back in the fridge
    intent: put
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: the cup on the counter and the milk belong in the fridge
    intent: put
    goal: (and (in Cup81 Refrigerator20) (in CowsMilk-Product101 Refrigerator20))
  - text: bring me the cheese and the milk goes in the fridge
    steps: [bring, put]
    goal: (then (bring Cheese25) (in CowsMilk-Product101 Refrigerator20))
  - text: the milk goes
    error: true
  # two statements are two puts; "which cup goes in ..." asks, it is no put
  - text: the cup on the counter goes in the dishwasher, the milk goes in the fridge
    steps: [put, put]
    goal: (then (in Cup81 Dishwasher30) (in CowsMilk-Product101 Refrigerator20))
  - text: which cup goes in the dishwasher
    error: true
  # elsewhere "first" is a word of the noun phrase, not an order
  - text: bring me the first cup
    intent: bring
    goal: bring Cup114
  # "leave X on Y" puts it there; "leave X alone" or "where it is" touches nothing
  - text: leave the remote on the couch
    intent: put
    goal: (on RemoteControl113 Sofa110)
  # of several, "leave" means the one there already: it stays, and the next step takes
  # another
  - text: leave the cup on the counter and bring me the one from the coffee table
    steps: [put, bring]
    goal: (then (on Cup81 CounterTop80) (bring Cup114))
    answer: ["1. I'll leave Cup81 on the counter (CounterTop80), where it is."]
  # going somewhere is how a request is done; alone it asks for nothing
  - text: could you go to the living room and bring me the remote
    intent: bring
    goal: bring RemoteControl113
  - text: go to the kitchen
    error: true
    answer: [I go somewhere only to do something there]
  # what else is there: the excepted things are left out of the list, and said
  - text: what's in the fridge besides the cheese?
    intent: query
    query: {objects: ["http://knowrob.org/kb/knowrob.owl#Butter26", "http://knowrob.org/kb/knowrob.owl#Yogurt27"]}
    answer: ["In the fridge (Refrigerator20): Butter26 and Yogurt27, besides Cheese25."]
  - text: what is in the fridge apart from the milk
    intent: query
    answer: ["In the fridge (Refrigerator20): Butter26, Cheese25 and Yogurt27."]
  - text: bring me a few plates
    intent: bring
    answer: [you asked for a few, there are only 2]
  # what a fetched thing is for, said after it, changes nothing in which is brought
  - text: hey robot, can you grab me a book to read?
    intent: bring
    goal: bring Book111
  - text: bring me a cup to drink from
    intent: bring
    goal: bring Cup114
  # no map holds a floor: said so, not grounded as a trading floor
  - text: put the cup on the floor
    intent: put
    status: impossible
    goal: null
    answer: ["I don't put things on the floor: I put them in or on furniture"]
  # "put it back" after a step that carries it: where it was taken from
  - text: bring me the remote and then put it back
    steps: [bring, put-away]
    goal: (then (bring RemoteControl113) (on RemoteControl113 CoffeeTable112))
    answer: ["2. I'll put RemoteControl113 back on the coffee table (CoffeeTable112), where it was."]
  - text: bring me the cheese, then put it back in the fridge
    goal: (then (bring Cheese25) (in Cheese25 Refrigerator20))
    answer_lacks: [already in the fridge]
  # a quality no map records is said so, not answered yes for being there
  - text: is the cup on the counter dirty?
    intent: query
    goal: null
    query: {answer: null, unknown: ["http://knowrob.org/kb/knowrob.owl#Cup81"]}
    answer: [The map does not say whether Cup81 is dirty]
    answer_lacks: ["Yes"]
  - text: is the milk cold
    intent: query
    query: {answer: null}
    answer: [The map does not say whether the milk (CowsMilk-Product101) is cold]
  - text: check if the plates are clean
    intent: query
    answer: [The map does not say whether DinnerPlate102 and DinnerPlate44 are clean]
  # "stop" and "halt" cancel
  - text: stop!
    intent: none
    goal: null
    answer: [All right, I won't do anything.]
  # a closing word asks nothing more: answered once
  - text: thanks, that's all
    intent: none
    goal: null
    answer: [You're welcome.]
    answer_lacks: ["2."]
  - text: bring me the milk, that's all
    intent: bring
    goal: bring CowsMilk-Product101
  # "were" for "where", "list" for "tell me", "too" said after
  - text: were is the remote?
    intent: find
    objects: [{individual: RemoteControl113}]
  - text: list what is in the fridge
    intent: query
    answer: ["In the fridge (Refrigerator20): Butter26, Cheese25 and Yogurt27."]
  - text: bring me the shopping list
    error: true
    answer: [I don't see any shopping lists here]
  - text: bring me the cup too
    intent: bring
    goal: bring Cup114
  - text: leave the milk where it is
    intent: none
    goal: null
    answer: [I won't touch the milk]
  # opening or closing on request is not taken (the plan opens and closes on the way):
  # said so, with what it would be, and nothing planned
  - text: open the fridge
    intent: none
    goal: null
    status: impossible
    target: Refrigerator20
    answer: ["I don't open things on request: I open the fridge (Refrigerator20) myself"]
  - text: please close the top drawer
    intent: none
    status: impossible
    answer: [I don't close things on request]
  # what is taken out right after an "open" is taken from what was opened
  - text: open the top drawer and take out the cup
    error: true
    answer: ["I see 7 cups, but none is in or on the cutlery drawer."]
  - text: open the fridge and take out everything
    steps: [none, bring]
    goal: (holding Yogurt27)
  - text: open the fridge and take out the cheese
    steps: [none, bring]
    goal: (holding Cheese25)
  - text: open the cupboard and take out a cup
    steps: [none, bring]
    goal: (holding Cup46)
  # "the top drawer" as a landmark is that one, not any drawer
  - text: bring me the fork from the top drawer
    intent: bring
    goal: bring DinnerFork54
  - text: open the box of cereal
    intent: none
    status: impossible
    answer: ["I can't open BreakfastCereal45: I open furniture only"]
  - text: close the fridge door
    intent: none
    status: impossible
    answer: [I open Door21 myself]
  - text: open the bathtub
    intent: none
    status: impossible
    answer: [I see no bathtub here]
  - text: don't open the fridge
    intent: none
    negated: none
    answer: [All right, I won't open the fridge.]
  # "open" and "close" elsewhere are words of a phrase or a relation
  - text: bring me the open bottle
    intent: bring
    goal: bring homekb:Bottle
    search: true
  - text: put the cup close to the sink
    intent: put
    goal: null
  # ------------------------------------------------------------------ negation
  # "don't touch", "don't move", "leave ... alone": nothing to do, acknowledged
  - text: don't move the milk
    intent: none
    status: negated
    negated: put
    goal: null
    answer: [won't move the milk]
  - text: please don't touch the cups
    intent: none
    negated: put
    goal: null
    answer: [won't touch the cups]
  - text: leave the milk alone
    intent: none
    negated: put
    objects: [{individual: CowsMilk-Product101}]
    answer: [won't touch the milk]
  # a later step over many things leaves out what an earlier one spared
  - text: don't touch the books and tidy up
    steps: [none, tidy]
    except: [Book111, Book116, Book117]
    answer: [won't touch the books, leaving out Book111, Book116 and Book117]
  - text: throw everything away but leave the cans alone
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1) (in Pouch1 CanBin1))
    except: [Can1, Can2]
  - text: throw everything away and then leave the pouch alone
    map: recycling
    steps: [dispose, none]
    except: [Pouch1]
    answer: [won't touch the pouch]
  # "the bottle" of two, spared: neither is thrown away (the safe side)
  - text: don't throw the bottle away and then throw away everything
    map: recycling
    steps: [none, dispose]
    except: [Bottle1, Bottle2]
    goal: (and (in Can1 CanBin1) (in Can2 CanBin1) (in Pouch1 CanBin1))
  # not wanting the milk brought says nothing about putting it away
  - text: I don't want the milk, put everything away
    steps: [none, put-away]
    except: []
  - text: leave the milk where it is, then put everything away
    steps: [none, put-away]
    except: [CowsMilk-Product101]
    answer: [leaving out CowsMilk-Product101]
  - text: do not tidy up
    intent: none
    negated: tidy
    answer: [won't tidy up]
  - text: do not put the milk in the fridge
    intent: none
    negated: put
    goal: null
    answer: [won't]
  # ---------------------------------------------- found by a second reader (each was wrong)
  - text: put the sofa in the fridge
    intent: put
    status: impossible
    goal: null
    answer: ["I can't move the sofa (Sofa110): it is furniture"]
  - text: bring me the sofa
    intent: bring
    status: impossible
    answer: ["I can't move the sofa"]
  - text: throw away the table
    map: recycling
    intent: dispose
    status: impossible
    answer: [it is furniture]
  - text: put the milk next to the cheese
    intent: put
    status: impossible
    goal: null
    answer: ["I can put things in or on something, not next to it"]
  - text: bring me the crème brûlée
    error: true
    answer: [I don't see any creme brulees here, confidence 0.41]
  - text: bring me the cup cup cup cup cup cup cup
    error: true
    answer: [I don't see any]
  - text: bring me the robot
    error: true
    answer: [I don't see any robots here]
  - text: where is the robot vacuum
    intent: find
    goal: find knowrob:VacuumCleaner
    search: true
  - text: throw that away
    error: true
    answer: [I don't know what 'that' means here]
  - text: bring me 20 cups
    intent: bring
    objects: [{class: knowrob:Cup, min_confidence: 0.9}]
    answer: [you asked for 20, there are only 7]
  - text: recycle three bottles
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
    answer: [you asked for 3, there are only 2]
  - text: bring me the milk and the milk
    intent: bring
    goal: bring CowsMilk-Product101
  - text: bring me the cheese or the butter
    intent: bring
    goal: bring Cheese25
    answer: [you said the cheese or the butter]
  - text: bring me the unicorn or the butter
    intent: bring
    goal: bring Butter26
  - text: bring me the cheese instead of the milk
    intent: bring
    goal: bring Cheese25
    except: [CowsMilk-Product101]
  - text: pass the salt
    intent: bring
    status: search
    goal: bring knowrob:TableSalt
    search: true
  - text: give me something to drink
    intent: bring
    goal: bring CowsMilk-Product101
    objects: [{individual: CowsMilk-Product101, class: knowrob:Drink}]
  - text: would you be so kind as to bring me the milk
    intent: bring
    goal: bring CowsMilk-Product101
  - text: Bring me the “milk”
    intent: bring
    goal: bring CowsMilk-Product101
  - text: BRING ME THE MILK!!!
    intent: bring
    goal: bring CowsMilk-Product101
  - text: put the milk in the fridge. Then bring me the cheese!
    intent: put
    steps: [put, bring]
    goal: (then (in CowsMilk-Product101 Refrigerator20) (bring Cheese25))
  - text: find a cup
    intent: find
    goal: find Cup114
    answer: [To find a cup I'll]
  - text: where is the kitchen?
    intent: find
    goal: null
    answer: [The kitchen (Kitchen1) is a room of this home]
  - text: weigh the cups
    intent: weigh
    goal: (holding Cup114)
    answer: [one thing at a time]
  - text: is anything on the sofa
    intent: query
    objects: [{individual: Book111}]
    query: {exists: true}
  - text: what do we have in the fridge
    intent: query
    target: Refrigerator20
    answer: [Butter26, Cheese25 and Yogurt27]
  - text: empty the dishwasher
    intent: put-away
    target: Dishwasher30
    goal: >-
      (or (in Cup34 Cupboard90) (in Cup34 Drawer13) (in Cup34 Cupboard40) (in Cup34 Drawer50)
      (in Cup34 Drawer57) (in Cup34 Drawer61))
    answer: [I'll take Cup34 out of the dishwasher]
  - text: unload the cupboard except the cereal
    intent: put-away
    target: Cupboard40
    except: [BreakfastCereal45]
    goal: >-
      (and (or (in Cup46 Cupboard90) (in Cup46 Dishwasher30) (in Cup46 Drawer50) (in Cup46
      Drawer57) (in Cup46 Drawer61) (in Cup46 Drawer13)) (or (in DinnerPlate44 Cupboard90) (in
      DinnerPlate44 Dishwasher30) (in DinnerPlate44 Drawer50) (in DinnerPlate44 Drawer57) (in
      DinnerPlate44 Drawer61) (in DinnerPlate44 Drawer13)))
  - text: make the kitchen tidy
    intent: tidy
    target: Kitchen1
    goal: >-
      (and (in CowsMilk-Product101 Refrigerator20) (or (in Cup81 Cupboard90) (in Cup81
      Dishwasher30) (in Cup81 Cupboard40) (in Cup81 Drawer13) (in Cup81 Drawer50) (in Cup81
      Drawer57) (in Cup81 Drawer61)) (or (in DinnerFork83 Drawer50) (in DinnerFork83 Drawer57) (in
      DinnerFork83 Drawer61) (in DinnerFork83 Drawer13)) (or (in DinnerPlate102 Cupboard40) (in
      DinnerPlate102 Drawer50) (in DinnerPlate102 Drawer57) (in DinnerPlate102 Drawer61) (in
      DinnerPlate102 Dishwasher30) (in DinnerPlate102 Cupboard90) (in DinnerPlate102 Drawer13)))
  - text: tidy up but don't touch the books
    intent: tidy
    except: [Book111, Book116, Book117]
  - text: take out the trash
    map: recycling
    intent: dispose
    goal: >-
      (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1) (in Can1 CanBin1) (in Can2 CanBin1)
      (in Pouch1 CanBin1))
  - text: recycle everything
    map: recycling
    intent: dispose
    goal: >-
      (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1) (in Can1 CanBin1) (in Can2 CanBin1)
      (in Pouch1 CanBin1))
    answer: [Bottle1 and Bottle2 into BottleBin1, Mug1 is not waste]
    # two bins: no one target, the goal says which
    target: null
  - text: throw everything away except the pouch
    map: recycling
    intent: dispose
    except: [Pouch1]
    goal: >-
      (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1) (in Can1 CanBin1) (in Can2 CanBin1))
  - text: don't recycle the cans but recycle the bottles
    map: recycling
    intent: dispose
    steps: [none, dispose]
    negated: dispose
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
  - text: I don't want the milk
    intent: none
    status: negated
    negated: bring
    goal: null
    answer: [won't bring the milk]
  - text: don't bring me anything
    intent: none
    negated: bring
    answer: [won't bring anything]
  # the map may be out of date: a find looks where it was told to, and only there
  - text: find the milk in the fridge
    intent: find
    status: search
    goal: find knowrob:Milk within Refrigerator20
    answer: ["I see the milk (CowsMilk-Product101), but it is not in the fridge; I'll search the fridge (Refrigerator20) for it"]
    search: true
  - text: look for a book in the kitchen
    intent: find
    status: search
    goal: find knowrob:BookCopy within Kitchen1
    answer: ["I see 3 books, but none is in the kitchen; I'll search the kitchen (Kitchen1) for one"]
    search: true
  # a kind the ontology lacks ("cat food" is a food): the home's other kinds of food
  # are not it, so it is searched for; "breakfast food" names the breakfast cereal
  - text: where is the cat food
    intent: find
    goal: find knowrob:Food
    answer: ["I don't see a cat food in the map"]
    search: true
  - text: bring me the breakfast food
    intent: bring
    goal: bring BreakfastCereal45
  # "X for the Y" inside a noun phrase is the compound "Y X"
  - text: where is the food for the cat
    intent: find
    goal: find knowrob:Food
    answer: ["I don't see a cat food in the map"]
    search: true
  - text: put the food for the cat in the cupboard
    error: true
    answer: ["I don't see any cat foods here"]
  - text: bring me the milk for the kids
    intent: bring
    goal: bring CowsMilk-Product101
  - text: where is my tennis ball in the living room?
    intent: find
    goal: find knowrob:Ball within LivingRoom1
    answer: ["I don't see a tennis ball in the map; I'll search the living room (LivingRoom1) for it"]
    search: true
  - text: look for a cup in the living room
    intent: find
    goal: find Cup114 within LivingRoom1
    answer: [Cup114 was last seen on the coffee table]
    search: true
  - text: find a book in the garage
    error: true
    answer: [I see 3 books, but there is no garage here]
  # several places named: the one that holds it, or none to search
  - text: find the saucer in the drawers
    intent: find
    goal: find Saucer65 within Drawer61
    search: true
  - text: find a cup in the room
    intent: find
    goal: find Cup114 within LivingRoom1
    search: true
  - text: find a book in the drawers
    error: true
    answer: [I see 3 books, but none is in the drawers]
  # furniture is not searched for: the map says where it stands
  - text: find the fridge in the living room
    error: true
    answer: [I see the fridge (Refrigerator20), but it is not in the living room]
  # "it" keeps where the find looked
  - text: find a book in the kitchen and then bring it
    intent: find
    steps: [find, bring]
    goal: (then (find knowrob:BookCopy within Kitchen1) (bring knowrob:BookCopy within Kitchen1))
    answer: [I'll bring you the book I find in the kitchen]
    search: true
  # a verb left out only after a verb with a place: here every "and the cup on the
  # counter" was also a clause of its own (2^n readings; 15 of them took 16 s)
  - text: bring me the cup on the counter and the cup on the counter and the cup on the counter and the cup on the counter and the cup on the counter and the cup on the counter and the cup on the counter and the cup on the counter
    intent: bring
    goal: bring Cup81
  - text: please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please please bring me the milk
    error: true
    answer: [more than 60 words]
  - text: don't put the milk in the fridge and the cheese in the cupboard
    intent: none
    steps: [none, none]
    negated: put
    goal: null
    answer: [won't put the milk in the fridge, won't put the cheese in the cupboard]
  - text: tidy the kitchen and then the living room
    intent: tidy
    steps: [tidy, tidy]
    answer: [I'll put Book111 and Cup114 where they belong]
  - text: is the pouch on the left table
    map: recycling
    intent: query
    target: TableA
    query: {holds: false}
    answer: [Pouch1 is on the right table]
  - text: put the fork in a drawer
    intent: put
    goal: (in DinnerFork83 Drawer50)
    target: Drawer50
  - text: put the cups in a cupboard
    intent: put
    target: Cupboard40
  - text: bring me please the milk
    intent: bring
    goal: bring CowsMilk-Product101
  - text: bring me the milk and thank you
    intent: bring
    goal: bring CowsMilk-Product101
  - text: can you tell me where the milk is?
    intent: find
    goal: find CowsMilk-Product101
  - text: show me the cheese
    intent: find
    goal: find Cheese25
  - text: I can't find my keys
    intent: find
    status: search
    goal: find homekb:Keys
    search: true
  - text: where're my keys
    intent: find
    goal: find homekb:Keys
    search: true
  - text: take the cup off the counter
    intent: bring
    goal: (holding Cup81)
  - text: get the fork off the counter
    intent: bring
    goal: bring DinnerFork83
  - text: put the milk where it belongs
    intent: put-away
    goal: (in CowsMilk-Product101 Refrigerator20)
  # other relations than in and on are computed (belowOf, toTheLeftOf, near ...)
  - text: what's under the table
    intent: query
    status: ambiguous
    query: {relation: below, objects: []}
    answer: [There is nothing under the coffee table (CoffeeTable112).]
  - text: what is next to the milk
    intent: query
    query: {relation: side, objects: [http://knowrob.org/kb/knowrob.owl#DinnerPlate102]}
    answer: ["Next to the milk (CowsMilk-Product101): DinnerPlate102."]
  - text: what is above the cutlery drawer
    intent: query
    query: {objects: [http://knowrob.org/kb/knowrob.owl#DinnerFork83]}
  - text: bring me one of the cups
    intent: bring
    goal: bring Cup114
  - text: bring me a few cups
    intent: bring
    goal: (then (bring Cup114) (bring Cup46) (bring Cup81))
  - text: bring me the plates and the forks except the one in the drawer
    intent: bring
    except: [DinnerFork54]
    goal: (then (bring DinnerPlate102) (bring DinnerPlate44) (bring DinnerFork83))
  - text: bring me 0 cups
    error: true
    answer: [You asked for 0 cups]
  - text: recycle 1 bottle
    error: true
    answer: [I don't see any bottles here]
  - text: count 3 cups
    intent: count
    query: {count: 7}
    answer: [There are 7 cups]
  - text: put the can in the bin
    map: recycling
    intent: put
    goal: (in Can1 CanBin1)
    answer: [I took CanBin1, where Can1 belongs]
  # "next to", "beside", "by": close by (within 0.5 m), whichever side
  # out of place: in none of the storage places the preferences or storage rules give
  - text: what is out of place in the kitchen?
    intent: query
    goal: null
    query: {answer: true}
    answer: ["The milk (CowsMilk-Product101) is on the kitchen table (KitchenTable100); it belongs in the fridge (Refrigerator20).", "DinnerFork83 is on the counter (CounterTop80)"]
  - text: is anything out of place in the fridge
    intent: query
    query: {answer: false, out_of_place: []}
    answer: ["No: Butter26, Cheese25 and Yogurt27 are where they belong."]
  - text: is the milk where it belongs?
    intent: query
    query: {answer: false}
    answer: ["No: the milk (CowsMilk-Product101) is on the kitchen table"]
  - text: is the cheese where it belongs
    intent: query
    query: {answer: true}
    answer: ["Yes: Cheese25 is where it belongs."]
  - text: which cups are out of place
    intent: query
    answer: ["Cup114 is on the coffee table (CoffeeTable112)", "Cup81 is on the counter (CounterTop80)"]
  - text: is the milk out of place
    intent: query
    query: {answer: true}
  - text: which cups are out of place? put them in the dishwasher
    steps: [query, put]
    goal: (and (in Cup114 Dishwasher30) (in Cup81 Dishwasher30))
  # "except two" before the place: the place is still where to
  - text: put all the cups except two in the dishwasher
    intent: put
    goal: (and (in Cup114 Dishwasher30) (in Cup46 Dishwasher30) (in Cup81 Dishwasher30) (in Cup95 Dishwasher30) (in Cup34 Dishwasher30))
    answer: [I leave Cup94 and Cup67, as you said all but 2, the farthest from me]
    answer_lacks: [the map does not say]
  # "is the X bigger than the Y": whether the first is, with the figures
  - text: is the plate bigger than the cup?
    intent: query
    goal: null
    query: {answer: true}
    answer: ["Yes: DinnerPlate102 is bigger: 1.2 l, against 0.6 l for Cup114."]
  - text: is the cup on the table bigger than the plate
    intent: query
    query: {answer: false}
    answer: ["No: DinnerPlate102 is bigger"]
    answer_lacks: [does not say]
  - text: is the milk closer to the sofa than the cereal
    intent: query
    query: {answer: true}
    answer: ["Yes: the milk (CowsMilk-Product101) is closer to the sofa (Sofa110): 4.17 m, against 4.30 m for BreakfastCereal45."]
  - text: is the cheese heavier than the butter
    intent: query
    query: {answer: null}
    answer: [The map does not say how heavy Cheese25 and Butter26 are.]
  # a quality said between "something" and its purpose belongs to the thing
  - text: bring me something cold to drink
    intent: bring
    goal: bring CowsMilk-Product101
    answer: [the map does not say whether it is cold]
  - text: is there anything cold to drink in the fridge
    intent: query
    query: {exists: false}
    answer: ["No, I don't see anything cold to drink in the fridge."]
  # an excepted place leaves what is in or on it
  - text: tidy up everything except the living room
    intent: tidy
    except: [Book111, Book116, Book117, Cup114, RemoteControl113]
    goal: >-
      (and (in CowsMilk-Product101 Refrigerator20) (or (in Cup81 Cupboard90) (in Cup81
      Dishwasher30) (in Cup81 Cupboard40) (in Cup81 Drawer13) (in Cup81 Drawer50) (in Cup81
      Drawer57) (in Cup81 Drawer61)) (or (in DinnerFork83 Drawer50) (in DinnerFork83 Drawer57)
      (in DinnerFork83 Drawer61) (in DinnerFork83 Drawer13)) (or (in DinnerPlate102
      Cupboard40) (in DinnerPlate102 Drawer50) (in DinnerPlate102 Drawer57) (in DinnerPlate102
      Drawer61) (in DinnerPlate102 Dishwasher30) (in DinnerPlate102 Cupboard90) (in
      DinnerPlate102 Drawer13)))
  - text: put everything away except what is on the coffee table
    intent: put-away
    except: [Cup114, RemoteControl113]
    answer: [leaving out Cup114 and RemoteControl113.]
  - text: tidy up everything but leave the sofa
    intent: tidy
    except: [Book111]
  - text: tidy up everything
    intent: tidy
    goal: tidy
  - text: how many cups are out of place?
    intent: count
    goal: null
    query: {count: 2, out_of_place: ["http://knowrob.org/kb/knowrob.owl#Cup114", "http://knowrob.org/kb/knowrob.owl#Cup81"]}
    answer: ["2 cups are out of place; 5 are where they belong. Cup114 is on the coffee table"]
  - text: how many things in the fridge are where they belong
    intent: count
    query: {count: 3, out_of_place: []}
    answer: ["3 things are where they belong."]
  - text: how many milks are out of place
    intent: count
    query: {count: 1}
    answer: ["1 milk is out of place. The milk (CowsMilk-Product101) is on the kitchen table"]
  # whether a thing belongs in a place, and what belongs there
  - text: does the milk belong in the fridge?
    intent: query
    goal: null
    query: {answer: true}
    answer: ["Yes: the milk (CowsMilk-Product101) belongs in the fridge (Refrigerator20), by the ontology's storage rules (knowrob:Perishable)."]
  - text: should the milk be in the cupboard
    intent: query
    query: {answer: false}
    answer: ["No: the milk (CowsMilk-Product101) belongs in the fridge (Refrigerator20)"]
  - text: does a vase belong on the kitchen table
    intent: query
    query: {answer: false}
    answer: ["the kitchen table (KitchenTable100) scores"]
  - text: what belongs in the fridge
    intent: query
    answer: ["Butter26, Cheese25, CowsMilk-Product101 and Yogurt27 belong in the fridge (Refrigerator20). The milk (CowsMilk-Product101) is on the kitchen table (KitchenTable100) now."]
  - text: what should go on the bookshelf
    intent: query
    query: {elsewhere: [http://knowrob.org/kb/knowrob.owl#Book111]}
    answer: ["Book111, Book116 and Book117 belong on the bookshelf (Shelf115)."]
  - text: what belongs in the oven
    intent: query
    answer: ["Nothing here belongs in the oven (Oven70), that I know of."]
  # a state said as an attribute is the map's state: open or closed, empty or full
  - text: count the empty drawers
    intent: count
    query: {count: 1}
    answer: ["There is 1 empty drawer: Drawer57."]
  - text: count the open drawers
    intent: count
    query: {count: 0}
  - text: how many drawers are closed
    intent: count
    query: {count: 4}
  - text: how many drawers are empty?
    intent: count
    query: {count: 1}
  - text: put the cup on the counter in the empty drawer
    intent: put
    goal: (in Cup81 Drawer57)
  - text: put the cup in the open drawer
    error: true
    answer: ["There is no open drawer here"]
  - text: what room is the sofa in
    intent: query
    answer: ["Sofa110 is in the living room (LivingRoom1)."]
  - text: what is the cheese in
    intent: find
    goal: find Cheese25
  # "from" after the last of several things, or after "then": of that one
  - text: bring me the remote and then the book from the sofa
    intent: bring
    goal: (then (bring RemoteControl113) (bring Book111))
  - text: bring me the remote and the book from the sofa
    intent: bring
    goal: (then (bring RemoteControl113) (bring Book111))
  # a check of another relation than in or on asks that relation (it was read as "in")
  - text: is the milk next to the plate
    intent: query
    query: {holds: true}
    answer: ["Yes: the milk (CowsMilk-Product101) is next to DinnerPlate102."]
  # the oven stands right beside the drawers' unit, the dishwasher 0.6 m from it
  - text: is the cutlery drawer near the oven
    intent: query
    query: {holds: true}
  - text: is the cutlery drawer near the dishwasher
    intent: query
    query: {holds: false}
    answer: ["No: the cutlery drawer (Drawer50) is not near the dishwasher (Dishwasher30)."]
  # "take out the trash" throws it away; "take out the cup" picks it up
  - text: take out the mug
    map: recycling
    intent: bring
    goal: (holding Mug1)
  # a mug among them: taken out, not thrown away on a guess (one hand: one of them)
  - text: take out the can and the mug
    map: recycling
    intent: bring
    goal: (holding Can1)
    answer: ["I have one hand"]
  - text: take out the cans
    map: recycling
    intent: dispose
    goal: (and (in Can1 CanBin1) (in Can2 CanBin1))
  # the particle after the things, and a source
  - text: take the cans out
    map: recycling
    intent: dispose
    goal: (and (in Can1 CanBin1) (in Can2 CanBin1))
  - text: take out the cheese from the fridge
    intent: bring
    goal: (holding Cheese25)
  - text: open the fridge and take the cheese out
    steps: [none, bring]
    goal: (holding Cheese25)
  - text: take out the trash
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1) (in Can1 CanBin1) (in Can2 CanBin1) (in Pouch1 CanBin1))
  # a quantifier after the noun
  - text: are the drawers all closed
    intent: query
    query: {answer: true}
  # food that is a drink too (milk) is not what "something to eat" means
  - text: bring me something to eat
    intent: bring
    goal: bring BreakfastCereal45
  - text: I'm hungry
    intent: bring
    goal: bring BreakfastCereal45
  # "return": put back (to where it belongs when no place is said); "bring back": bring
  - text: return the book to the shelf
    intent: put
    goal: (in Book111 Shelf115)
  - text: return the book
    intent: put-away
    goal: (in Book111 Shelf115)
  - text: bring back the remote
    intent: bring
    goal: bring RemoteControl113
  - text: bring me the plate next to the milk
    intent: bring
    goal: bring DinnerPlate102
  - text: bring me the remote control next to the book
    error: true
    answer: ["I see RemoteControl113, but it is not next to the book."]
  # the place read as where to put, not as where the remote is: the remote is not there
  - text: put the remote control next to the book on the sofa
    intent: put
    status: impossible
    goal: null
    answer: ["I can put things in or on something, not next to it."]
  # "closest to", "nearest to", "farthest from": of several, the one at that distance
  # from the landmark (the gap between their boxes), not a place to put it
  - text: bring me the cup closest to the sofa
    intent: bring
    goal: bring Cup114
    objects: [{individual: Cup114}]
  - text: bring me the cup farthest from the sofa
    intent: bring
    goal: bring Cup67
  - text: put the cup that is nearest to the milk in the dishwasher
    intent: put
    goal: (in Cup46 Dishwasher30)
  - text: get the fork nearest to the sink
    error: true
    answer: ["I see 2 forks, but there is no sink here."]
  - text: which cup is closest to the sofa
    intent: query
    target: Sofa110
    answer: ["Cup114 is on the coffee table (CoffeeTable112), 1.23 m from the sofa (Sofa110)."]
  - text: which book is furthest from the sofa
    intent: query
    answer: ["m from the sofa (Sofa110)."]
  # the rank binds loosest: of the cups in the wall cupboard, the closest to the fridge
  - text: which cup in the wall cupboard is closest to the fridge
    intent: query
    answer: ["Cup94 is in the wall cupboard (Cupboard90), 0.56 m from the fridge (Refrigerator20)."]
  - text: bring me the cup in the wall cupboard farthest from the fridge
    intent: bring
    goal: bring Cup95
  # ties are said, not broken silently
  - text: which drawer is farthest from the fridge
    intent: query
    answer: ["3 are equally far: the cutlery drawer (Drawer50) is in the kitchen (Kitchen1), 1.60 m from the fridge (Refrigerator20); Drawer57"]
  - text: which can is closest to the bottle
    map: recycling
    intent: query
    answer: ["2 are equally near: Can2 is on the right table (TableB), 0.55 m from Bottle2; Can1"]
  # a check with a relation nothing computes
  - text: is the cup to the sofa
    intent: query
    status: impossible
    answer: ["not whether it is to it."]
  # other orders of the rank phrase
  - text: bring me the closest cup to the sofa
    intent: bring
    goal: bring Cup114
  - text: bring me the cup nearest the sofa
    intent: bring
    goal: bring Cup114
  - text: which cup is the closest to the sofa
    intent: query
    answer: ["Cup114 is on the coffee table (CoffeeTable112), 1.23 m from the sofa (Sofa110)."]
  # a number says how many are closest
  - text: bring me the two cups closest to the sofa
    intent: bring
    goal: (then (bring Cup114) (bring Cup46))
  - text: bring me the cup closest to the dog
    error: true
    answer: ["I see 7 cups, but there is no dog here."]
  - text: which can is closest to the can bin
    map: recycling
    intent: query
    answer: ["Can2 is on the right table (TableB), 2.81 m from CanBin1."]
  - text: throw away the bottle farthest from the bottle bin
    map: recycling
    intent: dispose
    goal: (in Bottle2 BottleBin1)
  # "which is the biggest plate", "what is the top drawer": which one the words mean
  - text: which is the top drawer
    intent: query
    query: {objects: ["http://knowrob.org/kb/knowrob.owl#Drawer50"]}
    answer: ["The cutlery drawer (Drawer50) is in the kitchen (Kitchen1)."]
  - text: which drawer is the bottom one
    intent: query
    answer: ["Drawer61 is in the kitchen (Kitchen1)."]
  # position and size ties are named, not broken silently
  - text: which is the highest cup
    intent: query
    query: {objects: ["http://knowrob.org/kb/knowrob.owl#Cup94", "http://knowrob.org/kb/knowrob.owl#Cup95"]}
  - text: which is the biggest bin
    map: recycling
    intent: query
    answer: ["BottleBin1 is in the utility room (Utility1); CanBin1 is in the utility room (Utility1)."]
  - text: bring me the top cup
    intent: bring
    goal: bring Cup95
    answer: ["there are 2 cups: Cup95 in the wall cupboard (Cupboard90) and Cup94 in the wall cupboard (Cupboard90)"]
  - text: which is the farthest cup
    intent: query
    answer: ["Cup67 is in the tall pull-out (Drawer13). (I took Cup67, the farthest of 7 from me)"]
  - text: what is the milk
    intent: query
    answer: ["The milk (CowsMilk-Product101) is on the kitchen table (KitchenTable100)."]
  - text: what is the biggest thing on the kitchen table
    intent: query
    answer: ["DinnerPlate102 is on the kitchen table (KitchenTable100)."]
  - text: which plate is the biggest
    intent: query
    answer: ["DinnerPlate102 is on the kitchen table (KitchenTable100); DinnerPlate44 is in the cupboard (Cupboard40). (they are all the same size)"]
  - text: what is it
    error: true
    answer: ["I don't know what 'it' means here"]
  # a rank with no noun is of things (not furniture), not what is in or on the
  # landmark; with a number, that many, nearest first (distances checked by hand)
  - text: what is closest to the can bin
    map: recycling
    intent: query
    answer: ["Mug1 is on the right table (TableB), 2.53 m from CanBin1."]
  - text: what is closest to the sofa
    intent: query
    answer: ["Cup114 is on the coffee table (CoffeeTable112), 1.23 m from the sofa (Sofa110)."]
  - text: what is nearest to the fridge
    intent: query
    answer: ["Cup67 is in the tall pull-out (Drawer13), 0.15 m from the fridge (Refrigerator20)."]
  - text: what is the closest bottle to the can bin
    map: recycling
    intent: query
    answer: ["Bottle2 is on the right table (TableB), 2.85 m from CanBin1."]
  - text: which two cups are closest to the sofa
    intent: query
    answer: ["The 2 nearest: Cup114 is on the coffee table (CoffeeTable112), 1.23 m from the sofa (Sofa110); Cup46 is in the cupboard (Cupboard40), 4.63 m from the sofa (Sofa110)."]
  - text: which are the 3 cups farthest from the sofa
    intent: query
    answer: ["The 3 farthest: Cup67 is in the tall pull-out (Drawer13), 5.62 m", "Cup94 is in the wall cupboard (Cupboard90), 5.30 m", "Cup34 is in the dishwasher (Dishwasher30), 5.21 m"]
  - text: which 2 drawers are farthest from the fridge
    intent: query
    answer: ["The 2 farthest (3, with a tie): the cutlery drawer (Drawer50) is in the kitchen (Kitchen1), 1.60 m from the fridge (Refrigerator20)"]
  # "where you found it", "where it was": what holds it in the map
  - text: bring me the book from the sofa and then put it back where you found it
    steps: [bring, put]
    goal: (then (bring Book111) (on Book111 Sofa110))
    answer: ["2. I'll put Book111 back on the sofa (Sofa110), where it was."]
  - text: pick up the saucer and put it back where it was
    goal: (in Saucer65 Drawer61)
  # an earlier step moved it: back from there
  - text: put the book in the fridge and then put the book back where it was
    goal: (then (in Book111 Refrigerator20) (on Book111 Sofa110))
    answer: ["2. I'll put Book111 back on the sofa (Sofa110), where it was."]
  - text: put the remote back where you got it from
    intent: put
    goal: (on RemoteControl113 CoffeeTable112)
    answer: ["RemoteControl113 is on the coffee table (CoffeeTable112), where it was: nothing to put back."]
  # "everything that is on ...", "whatever is on ..."; "the tables": on any of them
  - text: recycle everything that is on the left table
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Can1 CanBin1))
  - text: recycle whatever is on the left table
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Can1 CanBin1))
  - text: how many things are on the tables
    map: recycling
    intent: count
    query: {count: 6}
  # what a refusal excepts is to be done: "but", ", just", "except"; not what it spares
  # with "but not", "and leave", "don't touch"
  - text: don't recycle the cans but not the bottles
    map: recycling
    intent: none
    goal: null
  - text: don't throw anything away and do not touch the mug
    map: recycling
    goal: null
  - text: don't recycle the cans and just recycle the bottles
    map: recycling
    steps: [none, dispose]
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
  - text: how many of the drawers are empty
    intent: count
    query: {count: 1}
  - text: what belongs in the kitchen
    answer: ["Butter26, Cheese25, CowsMilk-Product101"]
  - text: does the milk belong in the kitchen
    query: {answer: true}
  - text: which room is the book on the sofa in
    answer: ["Book111 is in the living room (LivingRoom1)."]
  # (what lies on the sofa is not behind it, nor next to it)
  - text: what is behind the sofa
    query: {objects: [http://knowrob.org/kb/knowrob.owl#RemoteControl113]}
  # the furniture beside it too; not the cup inside the tall pull-out beside it
  - text: what is next to the fridge
    query: {objects: [http://knowrob.org/kb/knowrob.owl#CounterTop80, http://knowrob.org/kb/knowrob.owl#Cupboard90, http://knowrob.org/kb/knowrob.owl#Dishwasher30, http://knowrob.org/kb/knowrob.owl#Drawer13]}
    answer: [the tall pull-out (Drawer13)]
    answer_lacks: [Cup67]
  - text: what is beside the dishwasher
    answer: ["Next to the dishwasher (Dishwasher30): Cup81, the counter (CounterTop80)"]
    answer_lacks: [Cup46, Cup67, BreakfastCereal45, DinnerPlate44]
  # the cups in one cupboard are next to each other, and not to the cupboard holding them
  - text: what is next to Cup94
    answer: ["Next to Cup94: Cup95."]
  - text: what is on top of the dishwasher
    query: {objects: []}
    answer: ["There is nothing on the dishwasher (Dishwasher30)."]
  - text: what is on the bookshelf
    query: {objects: [http://knowrob.org/kb/knowrob.owl#Book116, http://knowrob.org/kb/knowrob.owl#Book117]}
  - text: don't recycle the cans but the bottles
    map: recycling
    steps: [none, dispose]
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
    answer: ["All right, I won't throw the cans away."]
  - text: don't recycle the cans, just the bottles
    map: recycling
    steps: [none, dispose]
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
  - text: don't recycle the cans except the one on the left table
    map: recycling
    steps: [none, dispose]
    goal: (in Can1 CanBin1)
  - text: don't throw anything away except the cans
    map: recycling
    goal: (and (in Can1 CanBin1) (in Can2 CanBin1))
  - text: recycle only the bottles
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
  - text: throw away the can next to the mug
    map: recycling
    intent: dispose
    status: impossible
    answer: [not next to it]
  - text: put the milk into the milk
    intent: put
    status: impossible
    answer: [is no place to put things]
  # found by random requests: an empty answer and a traceback
  - text: is there a kitchen and a dog
    error: true
    answer: [I don't see any dogs here]
  - text: count the cups and the dogs
    error: true
    answer: [I don't see any dogs here]
  - text: empty the cheese into the fridge and then thing
    error: true
  - text: empty the dishwasher and then the cupboard
    intent: put-away
    steps: [put-away, put-away]
    answer: [out of the cupboard (Cupboard40)]
  - text: where are the cups
    intent: find
    search: true
    answer: [To find Cup46 I'll, 5 more searches in --json]
  - text: put the milk in the fridge and the cheese
    intent: put
    steps: [put, put]
    goal: (then (in CowsMilk-Product101 Refrigerator20) (in Cheese25 Refrigerator20))
  - text: put the milk in the fridge and the cheese and the butter
    intent: put
    steps: [put, put, put]
  # ------------------------------------------- pronouns play the part their clause gives
  # "it" / "them" are checked as a named phrase is (review: they skipped the role check)
  - text: find the fridge and then bring it
    intent: find
    status: impossible
    steps: [find, bring]
    goal: null
    answer: ["I can't move the fridge (Refrigerator20): it is furniture"]
  - text: where is the kitchen and then bring it
    intent: find
    status: impossible
    steps: [find, bring]
    goal: null
    answer: ["I can't move the kitchen (Kitchen1)"]
  - text: bring me the cup and then put it in it
    intent: bring
    status: impossible
    steps: [bring, put]
    goal: null
    answer: [Cup114 is no place to put things]
  - text: bring me the milk and then what is in it
    intent: bring
    status: impossible
    steps: [bring, query]
    goal: null
    answer: [The milk (CowsMilk-Product101) is no place things are kept in or on]
  - text: what is in the milk
    intent: query
    status: impossible
    goal: null
    answer: [no place things are kept in or on]
  # "them" is plural: all of what was named, not one of several
  - text: count the cups and then bring them
    intent: count
    status: ok
    steps: [count, bring]
    goal: >-
      (then (bring Cup114) (bring Cup46) (bring Cup81) (bring Cup95) (bring Cup34)
      (bring Cup94) (bring Cup67))
  - text: find the cups and then where are they
    intent: find
    status: ok
    steps: [find, find]
    search: true
  - text: count the cups and then bring it
    intent: count
    status: ambiguous
    goal: bring Cup114
    answer: [there are 7 things it could be]
  # everything named excepted: nothing is left, no search for what was excepted
  - text: bring me the cup except the cup
    error: true
    answer: [nothing is left]
  # --------------------------------------- any one thing, the things there, where did I
  - text: where have I put the butter
    intent: find
    goal: find Butter26
  - text: where did you keep the yogurt?
    intent: find
    goal: find Yogurt27
  - text: bring me something from the fridge
    intent: bring
    goal_one_of: [bring Yogurt27, bring Butter26, bring Cheese25]
    answer_lacks: [and]
  - text: get me anything from the fridge
    intent: bring
    goal_one_of: [bring Yogurt27, bring Butter26, bring Cheese25]
  - text: put something from the fridge on the counter
    intent: put
    goal_one_of: [(on Yogurt27 CounterTop80), (on Butter26 CounterTop80),
                  (on Cheese25 CounterTop80)]
  - text: throw away anything on the left table
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Can1 CanBin1))
  - text: bring me what is in the bottom drawer
    intent: bring
    goal: bring Saucer65
  - text: give me what's on the sofa
    intent: bring
    goal: bring Book111
  - text: put what is on the counter in the dishwasher
    intent: put
    goal: (and (in DinnerFork83 Dishwasher30) (in Cup81 Dishwasher30))
  - text: throw away whatever is on the left table
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Can1 CanBin1))
  - text: count what is in the fridge
    intent: count
    answer: [3 things, Yogurt27, Butter26, Cheese25]
  - text: show me what is in the fridge
    intent: query
    goal: null
    answer: [Butter26, Cheese25, Yogurt27]
  - text: what is in the fridge
    intent: query
    answer: [Butter26, Cheese25, Yogurt27]
  - text: tell me which cups are in the dishwasher
    intent: query
    goal: null
    answer: [Cup34 is in the dishwasher]
    answer_lacks: [Cup81]
  - text: can you tell me which drawer the saucer is in?
    intent: query
    answer: [Saucer65 is in Drawer61]
  - text: is the cheese in or on the fridge
    intent: query
    answer: [In the fridge, Cheese25 is in the fridge]
  - text: is the milk on or in the fridge
    intent: query
    answer: [Neither, on the kitchen table]
  - text: which cups are in the dishwasher or in the cupboard
    intent: query
    answer: [Cup34 is in the dishwasher, Cup46 is in the cupboard]
    answer_lacks: [Cup81]
  - text: is there a cup on the counter or on the coffee table
    intent: query
    answer: ["Yes:", Cup81 on the counter, Cup114 on the coffee table]
  - text: put the cup in or on the cupboard
    error: true
    answer: [I could not read a request in 'put the cup in or on the cupboard']
  # a place said with "a" or "any": any of that kind
  - text: which cups are in a cupboard
    intent: query
    answer: [Cup46 is in the cupboard, Cup95 and Cup94 are in the wall cupboard]
    answer_lacks: [Cup81, Cup34]
  - text: which cups are not in any cupboard
    intent: query
    answer: [Cup114, Cup81, Cup34, Cup67]
    answer_lacks: [Cup46, Cup94, Cup95]
  - text: how many cups are in a cupboard
    intent: count
    answer: [3 cups in a cupboard]
  - text: is there anything on a table
    intent: query
    answer: [RemoteControl113, CowsMilk-Product101, Cup114, DinnerPlate102]
    answer_lacks: [I took]
  - text: bring me the cup in a drawer
    intent: bring
    goal: bring Cup67
  - text: bring me a cup from a cupboard
    intent: bring
    goal_one_of: [bring Cup46, bring Cup94, bring Cup95]
  - text: bring me the things in the fridge
    intent: bring
    goal: (then (bring Yogurt27) (bring Butter26) (bring Cheese25))
  - text: bring me one of the things in the fridge
    intent: bring
    goal_one_of: [bring Yogurt27, bring Butter26, bring Cheese25]
  - text: what are the things on the sofa
    intent: query
    answer: [On the sofa, Book111]
  # a comma before polite words and a verb parts two steps
  - text: don't touch the books, just tidy up the living room
    steps: [none, tidy]
    answer: [won't touch the books, leaving out Book111]
  - text: bring me the milk, please put the cup on the counter in the dishwasher
    steps: [bring, put]
    goal: (then (bring CowsMilk-Product101) (in Cup81 Dishwasher30))
  - text: put away everything from the counter except the fork
    intent: put-away
    answer: [Cup81 where it belongs]
    answer_lacks: [DinnerFork83 where]
  - text: put everything from the counter in the dishwasher
    intent: put
    goal: (and (in DinnerFork83 Dishwasher30) (in Cup81 Dishwasher30))
  # the person's "my" is "your" in the reply
  - text: don't touch my books
    intent: none
    answer: [won't touch your books]
  - text: where's my cereal
    intent: find
    answer: [To find your cereal]
  # each thing from its own place, all to one place
  - text: put the cup from the coffee table and the cup from the counter in the dishwasher
    intent: put
    goal: (and (in Cup114 Dishwasher30) (in Cup81 Dishwasher30))
  - text: put the milk from the table and the cheese in the fridge
    intent: put
    goal: (and (in CowsMilk-Product101 Refrigerator20) (in Cheese25 Refrigerator20))
  - text: throw the can from the left table and the bottle from the right table away
    map: recycling
    intent: dispose
    goal: (and (in Can1 CanBin1) (in Bottle2 BottleBin1))
  - text: throw away the can from the left table
    map: recycling
    intent: dispose
    goal: (in Can1 CanBin1)
  - text: recycle the can from the left table
    map: recycling
    intent: dispose
    goal: (in Can1 CanBin1)
  # found by a second reader of the rewrites
  - text: bring me the cheese from the fridge and the book from the shelf in the living room
    steps: [bring, bring]
    answer: [Cheese25, Book11]
  - text: move the cup from the coffee table and put it in the dishwasher
    intent: put
    goal: (in Cup114 Dishwasher30)
  - text: bring me the pouch and throw away the can from the left table
    map: recycling
    steps: [bring, dispose]
    answer: [Pouch1, Can1 into CanBin1]
  - text: tell me which of the drawers the fork is in
    intent: query
    answer: [DinnerFork54 is in the cutlery drawer]
  - text: please tell me which drawer the saucer is in, please
    intent: query
    answer: [Saucer65 is in Drawer61]
  - text: bring me all the things in the fridge
    intent: bring
    goal: (then (bring Yogurt27) (bring Butter26) (bring Cheese25))
  # ------------------------------------- seventh session: what the fifteenth held-out set
  # and the last stop's note found ("what do you see", "keep", a "from" of two places,
  # "not" in a relative clause, "a table" in a question, a move said twice)
  - text: what do you see on the coffee table
    intent: query
    answer: ["On the coffee table (CoffeeTable112): Cup114 and RemoteControl113."]
  - text: what can you see in the fridge
    intent: query
    answer: ["In the fridge (Refrigerator20): Butter26, Cheese25 and Yogurt27."]
  - text: keep the cheese where it is
    intent: none
    status: negated
    answer: ["I won't touch the cheese"]
  - text: keep the milk in the fridge
    intent: put
    goal: (in CowsMilk-Product101 Refrigerator20)
  - text: put the cups from the coffee table and the counter in the dishwasher
    intent: put
    goal: (and (in Cup114 Dishwasher30) (in Cup81 Dishwasher30))
  - text: put the cups on the coffee table and the counter in the dishwasher
    intent: put
    goal: (and (in Cup114 Dishwasher30) (in Cup81 Dishwasher30))
  - text: put the cups on the coffee table or the counter in the dishwasher
    intent: put
    goal: (in Cup114 Dishwasher30)
  - text: put the cup on the counter and the milk in the fridge
    steps: [put, put]
    goal: (then (on Cup114 CounterTop80) (in CowsMilk-Product101 Refrigerator20))
  - text: bring me the books that are not on the shelf
    intent: bring
    goal: bring Book111
  - text: bring me the books not on the shelf
    intent: bring
    goal: bring Book111
  - text: put the cups that aren't in the cupboard in the dishwasher
    intent: put
    goal: (and (in Cup114 Dishwasher30) (in Cup81 Dishwasher30) (in Cup95 Dishwasher30) (in Cup94 Dishwasher30) (in Cup67 Dishwasher30) (in Cup34 Dishwasher30))
  - text: put the cup that is not on the counter in the dishwasher
    intent: put
    goal: (in Cup114 Dishwasher30)
  - text: count the cups not in the wall cupboard
    intent: count
    answer: ["There are 5 cups not in the wall cupboard: Cup114, Cup46, Cup81, Cup34 and Cup67."]
  - text: bring me the book not on the unicorn
    error: true
    answer: ["I see 3 books, but there is no unicorn here."]
  - text: is there milk not in the fridge
    intent: query
    answer: ["Yes: CowsMilk-Product101 is on the kitchen table (KitchenTable100)."]
  - text: throw away the bottle not on the left table
    map: recycling
    intent: dispose
    goal: (in Bottle2 BottleBin1)
  - text: what is on a table
    intent: query
    answer: ["On the coffee table (CoffeeTable112): Cup114 and RemoteControl113; on the kitchen table (KitchenTable100): CowsMilk-Product101 and DinnerPlate102."]
  - text: what is in a drawer
    intent: query
    answer: ["nothing in Drawer57"]
  - text: is any drawer open
    intent: query
    answer: ["No: the tall pull-out (Drawer13), the cutlery drawer (Drawer50), Drawer57 and Drawer61 are closed."]
  - text: what is in the drawer
    intent: query
    answer: ["In the cutlery drawer (Drawer50): DinnerFork54."]
  - text: I'd like a cup of something, can you get me a cup?
    steps: [bring]
    goal: bring Cup114
  - text: bring me the milk and bring me the milk
    steps: [bring]
    goal: bring CowsMilk-Product101
  - text: recycle a bottle and then a bottle
    map: recycling
    steps: [dispose, dispose]
    goal: (then (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
  - text: recycle a bottle and then another one
    map: recycling
    steps: [dispose, dispose]
    goal: (then (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
  - text: throw away a bottle and then another
    map: recycling
    steps: [dispose, dispose]
    goal: (then (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
  - text: recycle a can, then another
    map: recycling
    steps: [dispose, dispose]
    goal: (then (in Can1 CanBin1) (in Can2 CanBin1))
  - text: bring me a cup and then another one
    steps: [bring, bring]
    goal: (then (bring Cup114) (bring Cup46))
  - text: bring me the cups from the coffee table and the counter
    steps: [bring, bring]
    goal: (then (bring Cup114) (bring Cup81))
  - text: bring me the cheese from the fridge and the cup
    steps: [bring, bring]
    goal: (then (bring Cheese25) (bring Cup114))
  # a probing helper's findings (seventh session)
  - text: how many cups are there in the house?
    intent: count
    answer: ["There are 7 cups"]
  - text: is there milk at home
    intent: query
    answer: ["Yes: CowsMilk-Product101 on the kitchen table (KitchenTable100)."]
  - text: where in the house is the milk
    intent: find
    goal: find CowsMilk-Product101
  - text: what's on the coffee table and the kitchen table?
    steps: [query, query]
    answer: ["1. On the coffee table (CoffeeTable112): Cup114 and RemoteControl113. 2. On the kitchen table (KitchenTable100): CowsMilk-Product101 and DinnerPlate102."]
  - text: what is on the counter and bring it to me
    steps: [query, bring]
  - text: bring me the cups on the coffee table and on the counter
    goal: (then (bring Cup114) (bring Cup81))
  - text: put the cups on the coffee table and on the counter in the dishwasher
    intent: put
    goal: (and (in Cup114 Dishwasher30) (in Cup81 Dishwasher30))
  - text: count the cups in the cupboard and in the dishwasher
    intent: count
    answer: ["There is 1 cup in the cupboard: Cup46; there is 1 cup in the dishwasher: Cup34."]
  - text: count the cup on the counter and the plates in the cupboard
    intent: count
    answer: ["There is 1 cup on the counter: Cup81; there is 1 plate in the cupboard: DinnerPlate44."]
  - text: how many cups are in the cupboard and the dishwasher
    steps: [count, count]
    answer: ["1. There is 1 cup in the cupboard: Cup46. 2. There is 1 cup in the dishwasher: Cup34."]
  - text: how many cups are there in the cupboard, the dishwasher and the fridge?
    steps: [count, count, count]
    answer: ["1. There is 1 cup in the cupboard: Cup46. 2. There is 1 cup in the dishwasher: Cup34. 3. I see no cups in the fridge"]
  - text: what is in the cupboard and in the dishwasher
    steps: [query, query]
    answer: ["1. In the cupboard (Cupboard40): BreakfastCereal45, Cup46 and DinnerPlate44. 2. In the dishwasher (Dishwasher30): Cup34."]
  - text: what's in the fridge, and the dishwasher?
    steps: [query, query]
    answer: ["1. In the fridge (Refrigerator20): Butter26, Cheese25 and Yogurt27. 2. In the dishwasher (Dishwasher30): Cup34."]
  - text: how many cups are in the cupboard, then bring me one
    steps: [count, bring]
  - text: could you fetch me the cerael from the cupboard
    error: true
    answer: ["I don't know the word 'cerael'; did you mean cereal?"]
  - text: bring me the plate from the kitchen table. no wait, the one in the cupboard
    intent: bring
    goal: bring DinnerPlate44
  # the one is the cup: the dishwasher on the coffee table is no place
  - text: put the cup on the counter in the dishwasher, no wait, the one on the coffee table
    intent: put
    goal: (in Cup114 Dishwasher30)
  - text: put the cup on the counter into the wall cupboard, then put the fork there too
    steps: [put, put]
    goal: (then (in Cup81 Cupboard90) (in DinnerFork83 Cupboard90))
  - text: put the milk in the fridge and put the cheese there as well
    steps: [put, put]
    goal: (then (in CowsMilk-Product101 Refrigerator20) (in Cheese25 Refrigerator20))
  # a cup's places said best first by the placement priors, not nearest first (the
  # cutlery drawer was named first)
  - text: what's out of place?
    intent: query
    answer: ["Cup114 is on the coffee table (CoffeeTable112); it belongs in the cupboard (Cupboard40), the wall cupboard (Cupboard90)"]
  - text: where do you keep the cups
    intent: query
    answer: ["belong in the cupboard (Cupboard40), the wall cupboard (Cupboard90)"]
  # a second probing helper's findings (seventh session)
  - text: so, where's the remote?
    intent: find
    goal: find RemoteControl113
  - text: well, bring me the milk
    intent: bring
    goal: bring CowsMilk-Product101
  - text: actually, forget it
    intent: none
    answer: ["All right, I won't do anything."]
  - text: never mind
    intent: none
    answer: ["All right, I won't do anything."]
  - text: how many cups are not in the dishwasher?
    intent: count
    answer: ["There are 6 cups not in the dishwasher: Cup114, Cup46, Cup81, Cup95, Cup94 and Cup67."]
  - text: how many cups aren't in a cupboard
    intent: count
    answer: ["There are 4 cups not in a cupboard: Cup114, Cup81, Cup34 and Cup67."]
  # a second reader's findings (seventh session)
  - text: bring me the cheese not in the fridge
    error: true
    answer: ["I see Cheese25, but it is in the fridge."]
  - text: find the cheese not in the fridge
    error: true
    answer: ["I see Cheese25, but it is in the fridge."]
  - text: what is in the nearest drawer
    intent: query
    answer: ["In the cutlery drawer (Drawer50): DinnerFork54."]
    answer_lacks: ["Drawer13"]
  - text: what is in the fridge and can you bring me the milk
    steps: [query, bring]
    goal: bring CowsMilk-Product101
  - text: bring me the milk, never mind
    intent: none
    goal: null
    answer: ["All right, I won't do anything."]
  - text: bring me the milk, never mind, bring me the cheese
    intent: bring
    goal: bring Cheese25
  - text: I'd like a cup and then another one
    steps: [bring, bring]
    goal: (then (bring Cup114) (bring Cup46))
  - text: bring me a cup and a plate and then another one
    goal: (then (then (bring Cup114) (bring DinnerPlate102)) (bring DinnerPlate44))
  # ------------------------------------------------------------------ a real KnowRob map
  - text: put the buttermilk away
    map: ccrl2
    intent: put-away
    goal: (in buttermilk1 Refrigerator67)
  - text: where is the buttermilk
    map: ccrl2
    intent: find
    goal: find buttermilk1
    answer: [in Oven19]
    search: true
  - text: what is in the refrigerator
    map: ccrl2
    intent: query
    target: Refrigerator67
    answer: [cheese1, milk1, sausage1]
  - text: count the drawers
    map: ccrl2
    intent: count
    query: {count: 18}
  - text: put the milk in the oven
    map: ccrl2
    intent: put
    goal: (in milk1 Oven19)
    answer: [usually kept in a refrigerator]
  - text: put the sausage away
    map: ccrl2
    intent: put-away
    goal: null
    answer: [sausage1 is already where it belongs]
  # a KnowRob map records no rooms: its counters are found by their class
  - text: pick up the milk and put it down
    map: ccrl2
    steps: [bring, put]
    goal: (then (holding milk1) (on milk1 CounterTop205))
  - text: put the milk down
    map: ccrl2
    intent: put
    goal: null
    answer: [milk1 is already down, in Refrigerator67]
  - text: set the table for two
    map: ccrl2
    error: true
    answer: [There is no table here (homekb:Table) to set.]
  # ------------------------------------------------------------------ nothing understood
  - text: ""
    error: true
  - text: blorf florb
    error: true
  - text: the
    error: true
  # a verb homekb lacks is named in the refusal
  - text: sing me a song
    error: true
    answer: ["I don't know how to sing (in 'sing me a song'): I can bring, find, put"]
  - text: could you please water the plants
    error: true
    answer: ["I don't know how to water"]
  # a word with no verb or noun in it is still only not read
  - text: blorf the cup
    error: true
    answer: ["I could not read a request in 'blorf the cup' (lost at 'blorf')"]
  # ------------------------------------------------------------------ typing slips
  # a grammar word one slip away is read as it, and the answer says so
  - text: brign me the milk
    intent: bring
    goal: bring CowsMilk-Product101
    answer: ["I read 'brign' as 'bring'"]
  - text: plese put the cheese in the fridge
    intent: put
    goal: (in Cheese25 Refrigerator20)
    answer: ["I read 'plese' as 'please'"]
  - text: whre is the milk
    intent: find
    answer: ["I read 'whre' as 'where'"]
  - text: culd you fecth me the butter and thne put it back
    steps: [bring, put-away]
    answer: ["I read 'culd' as 'could', 'fecth' as 'fetch', 'thne' as 'then'"]
  - text: thorw awya the can
    map: recycling
    intent: dispose
    answer: ["I read 'thorw' as 'throw', 'awya' as 'away'"]
  - text: recylce all the bottles
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
  # as near a name as a grammar word: read so only because nothing else reads
  - text: tiddy up the kitchen
    intent: tidy
    answer: ["I read 'tiddy' as 'tidy'"]
  # a misspelled noun is asked back, not guessed
  - text: brign me the chese
    error: true
    answer: ["did you mean cheese?"]
  # so is a misspelled noun in front of another: read by its head alone it is any table
  - text: bring me the cup on the coffe table
    error: true
    answer: ["I don't know the word 'coffe' (in 'bring me the cup on the coffe table'); did you mean coffee?"]
  - text: bring me Tim's cup
    intent: bring
    answer_lacks: [did you mean]
  # (an unknown word that is a slip from no compound name with the noun is left be)
  - text: bring me the ipad charger
    intent: bring
    search: true
    answer: [I'll search for it and bring it to you]
    answer_lacks: [did you mean]
  # level in the map's frame, "the right can" is the one on the table labelled right
  - text: recycle the right can
    map: recycling
    intent: dispose
    goal: (in Can2 CanBin1)
  - text: bring me the left can
    map: recycling
    intent: bring
    goal: bring Can1
  - text: where might I find the cereal
    intent: find
    goal: find BreakfastCereal45
  - text: where should I look for the remote
    intent: find
    goal: find RemoteControl113
  # a name of a person is no misspelled attribute ('Fred' is not 'red'), nor is an
  # adjective's superlative ('lightest' is not 'highest')
  - text: bring me Fred's book
    intent: bring
    answer_lacks: [I read]
  - text: bring me the lightest book
    intent: bring
    answer_lacks: [I read]
  - text: bring me the rightmost bottle
    map: recycling
    intent: bring
    goal: bring Bottle2
  - text: put the bottle in the botle bin
    map: recycling
    error: true
    answer: ["did you mean bottle?"]
  # a misspelled attribute word is read as the attribute, and said so
  - text: recycle the bottle on the rigth table
    map: recycling
    intent: dispose
    goal: (in Bottle2 BottleBin1)
    answer: ["I read 'rigth' as 'right'"]
  - text: throw away the bottle on the lefft table
    map: recycling
    intent: dispose
    goal: (in Bottle1 BottleBin1)
    answer: ["I read 'lefft' as 'left'"]
  # ------------------------------------------------------------------ a side for a place
  - text: put the cup on the left
    error: true
    answer: ["'on the left' says where on a place, not which place: say what to put it on (for example 'the table on the left')."]
  - text: put the cups at the bottom
    error: true
    answer: ["'at the bottom' says where on a place, not which place: say what to put them in or on."]
  - text: put the cup on the left side
    error: true
    answer: ["'on the left side' says where on a place"]
  - text: put the mug on the right
    map: recycling
    error: true
    answer: ["say what to put it on"]
  # a side of a named place is still a place
  - text: put the can on the left table
    map: recycling
    intent: put
    goal: (on Can2 TableA)
  # ------------------------------------------------------------------ counts over places
  - text: how many cups are in the cupboards and the drawers
    steps: [count, count]
    answer: ["1. There are 3 cups in the cupboards: Cup46, Cup95 and Cup94. 2. There is 1 cup in the drawers: Cup67."]
  - text: how many cups are in the cupboard and in the drawers
    steps: [count, count]
    answer: ["2. There is 1 cup in the drawers: Cup67."]
  # a plural after a singular place is more things counted: not guessed
  - text: how many cups are in the cupboard and the plates
    error: true
  - text: how many cups are in the cupboard and the dishwasher in total
    steps: [count, count]
    answer: ["1. There is 1 cup in the cupboard: Cup46. 2. There is 1 cup in the dishwasher: Cup34. In all: 2 cups."]
  - text: how many cups are there altogether in the cupboards, the drawers and the fridge
    steps: [count, count, count]
    answer: ["3. I see no cups in the fridge. In all: 4 cups."]
  # no total unless asked
  - text: how many cups are in the cupboards and the dishwasher
    steps: [count, count]
    answer: ["2. There is 1 cup in the dishwasher: Cup34."]
    answer_lacks: ["In all"]
  # ------------------------------------------------------------------ on or off
  # the map records no such state: said so, not guessed
  - text: is the oven on?
    intent: query
    answer: ["The map does not record whether the oven (Oven70) is on or off"]
  - text: could you check if the dishwasher is switched off
    intent: query
    answer: ["whether the dishwasher (Dishwasher30) is on or off"]
  - text: is the oven on or off
    intent: query
    answer: ["does not record whether the oven (Oven70) is on or off"]
  # "on" before a place is still where
  - text: is the milk on the kitchen table
    intent: query
    answer: ["Yes"]
  # ------------------------------------------------------------------ named by what it is for
  - text: bring me something to eat with
    intent: bring
    goal: bring DinnerFork83
  - text: could you get me something to drink from and something to read
    intent: bring
    goal: (then (bring Cup114) (bring Book111))
  - text: I need something to cut with
    intent: bring
    goal: bring knowrob:Knife
    search: true
  # a preposition before a noun is no part of the phrase
  - text: put something to the left of the sink
    status: impossible
    answer: ["I can put things in or on something, not to the left of it."]
  # ------------------------------------------------------------------ a meal's setting
  # breakfast: a bowl, a spoon and something to drink from (homekb:BreakfastSetting);
  # the table is one to eat at, not the coffee table with a cup on it
  - text: set the table for breakfast
    intent: put
    goal: (on Cup46 KitchenTable100)
    answer: ["for breakfast for one person: Cup46", "there is no bowl and no cutlery spoon here"]
  - text: set the coffee table for breakfast
    status: impossible
    answer: ["There is nothing more here to set the coffee table (CoffeeTable112) with (Cup114 is on it already; there is no bowl and no cutlery spoon here)."]
  # other meals: the plain place setting
  - text: set the table for lunch
    intent: put
    goal: (and (on Cup46 KitchenTable100) (on DinnerFork83 KitchenTable100))
  # ------------------------------------------------------------------ which of the things named
  - text: which cup is closer to the sofa, the one on the coffee table or the one on the counter
    intent: query
    answer: ["Cup114 is closer to the sofa (Sofa110): 1.23 m, against 4.83 m for Cup81."]
  # said as a yes-or-no question, it is the same choice (not "is X or Y on the counter")
  - text: is the cup on the coffee table or the cup on the counter closer to the sofa?
    intent: query
    answer: ["Cup114 is closer to the sofa (Sofa110)"]
    answer_lacks: ["Yes"]
  - text: which is farther from the fridge, the book on the sofa or the remote
    intent: query
    answer: ["RemoteControl113 is farther from the fridge (Refrigerator20): 6.76 m, against 6.34 m for Book111."]
  - text: which is taller, the milk or the cereal?
    intent: query
    answer: ["BreakfastCereal45 is taller: 30.0 cm, against 20.0 cm for the milk (CowsMilk-Product101)."]
  - text: which is smaller, the saucer or the plate in the cupboard
    intent: query
    answer: ["Saucer65 is smaller: 0.5 l, against 1.2 l for DinnerPlate44."]
  - text: which is bigger, the cup on the counter or the cup in the dishwasher
    intent: query
    answer: ["They are about the same"]
  # the map has no masses here: said so
  - text: is the milk or the cheese heavier
    intent: query
    answer: ["The map does not say how heavy the milk (CowsMilk-Product101) and Cheese25 are."]
  - text: which is closer to the sofa, the cup or the unicorn
    error: true
    answer: ["I don't see any unicorns here"]
  # the bottles are level along the map's y: the word picks the one on the table
  # labelled "right table"
  - text: throw away the right bottle
    map: recycling
    intent: dispose
    goal: (in Bottle2 BottleBin1)
    answer_lacks: ["none is further right"]
  # ------------------------------------------------------------------ a noun phrase and "please"
  - text: the milk, please
    intent: bring
    goal: bring CowsMilk-Product101
  - text: please, a cup from the cupboard and the cheese
    intent: bring
    goal: (then (bring Cup46) (bring Cheese25))
  - text: the butter please and then the yogurt
    steps: [bring, bring]
    goal: (then (bring Butter26) (bring Yogurt27))
  # without "please" a noun phrase alone is no request
  - text: the milk
    error: true
  - text: please
    error: true
  # ------------------------------------------------------------------ second probe's requests
  - text: which plate is bigger, the one on the kitchen table or the one in the cupboard?
    intent: query
    answer: ["They are about the same: 1.2 l for DinnerPlate102, 1.2 l for DinnerPlate44."]
  - text: which cup is taller, the one on the counter or the one on the coffee table
    intent: query
    answer: ["They are about the same: 10.0 cm for Cup114, 10.0 cm for Cup81."]
  - text: I wonder where the milk is
    intent: find
    goal: find CowsMilk-Product101
  - text: could you tell me where the cheese is kept?
    intent: query
    answer: ["Cheese25 belongs in the fridge (Refrigerator20)"]
  - text: I wonder which bin the cans belong in
    map: recycling
    intent: query
    answer: ["Can1 and Can2 belong in CanBin1"]
  - text: I can't find my book, the one that isn't on the shelf
    intent: find
    goal: find Book111
  - text: grab the book from the sofa, put it on the shelf with the others, and then bring me the remote
    goal: (then (in Book111 Shelf115) (bring RemoteControl113))
  # after a question that found several things, "it" is one of them, named; of those put
  # away, one with a place to go (the home has no place for the remote)
  - text: what is on the coffee table? put it away
    steps: [query, put-away]
    status: ambiguous
    answer: ["I'll put Cup114 where it belongs"]
  # "the ones" after two nouns are of both
  - text: recycle the cans and the bottles, except the ones on the right table
    map: recycling
    intent: dispose
    goal: (and (in Can1 CanBin1) (in Bottle1 BottleBin1))
  # all but a number: the farthest are left, and the answer says which
  - text: recycle all the bottles but one
    map: recycling
    intent: dispose
    goal: (in Bottle1 BottleBin1)
    answer: ["I leave Bottle2, as you said all but one, the farthest from me"]
  - text: recycle all but one of the bottles
    map: recycling
    intent: dispose
    goal: (in Bottle1 BottleBin1)
  - text: recycle all the cans and the bottles except 2
    map: recycling
    intent: dispose
    goal: (and (in Bottle1 BottleBin1) (in Bottle2 BottleBin1))
    answer: ["I leave Can1 and Can2, as you said all but 2"]
  # "it" as the place of a thing named: the one thing named before
  - text: get rid of the pouch, then recycle the can next to it, and finally bring me the mug
    map: recycling
    steps: [dispose, dispose, bring]
    goal: (then (in Pouch1 CanBin1) (in Can2 CanBin1) (bring Mug1))
  # a definite thing after a question that found things is the one found, if there is one
  - text: what is on the right table? throw the bottle away
    map: recycling
    steps: [query, dispose]
    goal: (in Bottle2 BottleBin1)
  - text: what's on the coffee table? bring me the cup
    steps: [query, bring]
    goal: bring Cup114
  # ------------------------------------------------------------------ second reader's cases
  # a word WordNet knows (inflected too) is no typing slip: a statement stays unread
  - text: discarded the bottles
    map: recycling
    error: true
    answer: ["lost at 'discarded'"]
  - text: thrown away the pouch
    map: recycling
    error: true
  - text: moved the cup to the table
    error: true
  # a superlative after "or" is a place's, not a choice
  - text: is the cup in the dishwasher or the drawer nearest to the fridge
    intent: query
    answer_lacks: ["against"]
  - text: is there a cup or a plate closest to the sofa
    intent: query
    answer: ["Yes"]
  # "with the other cups" says which drawer: the one with cups in it
  - text: put the cup in the drawer with the other cups
    intent: put
    goal: (in Cup114 Drawer13)
  # the grammar's own verb after "something to" is read as before
  - text: is there something to clean
    intent: query
    answer: ["No, I don't see anything to clean."]
  # a noun before a place is no verb homekb lacks; a verb with its particle is named whole
  - text: cup on the table?
    error: true
    answer: ["I could not read a request"]
  - text: turn off the oven
    error: true
    answer: ["I don't know how to turn off (in 'turn off the oven')"]
  # a reply to nothing asked is no thing asked for
  - text: yes please
    error: true
    answer: ["I could not read a request"]
  - text: thank you, the milk please
    intent: bring
    goal: bring CowsMilk-Product101
  # a thing said to be on or off: the same answer as for an appliance
  - text: is the milk on
    intent: query
    answer: ["The map does not record whether the milk (CowsMilk-Product101) is on or off"]
  - text: recycle all the bottles but 3
    map: recycling
    error: true
    answer: ["There are only 2 (bottles) here: all but 3 leaves none."]
  - text: how many things are on the counter and the coffee table in total
    steps: [count, count]
    answer: ["In all: 4 things."]
  - text: which is bigger, the cheese, the butter or the yogurt
    intent: query
    answer: ["Cheese25 is bigger: 0.5 l, against 0.4 l for Yogurt27 and 0.2 l for Butter26."]
  - text: put the cup at the front
    error: true
    answer: ["'at the front' says where on a place, not which place: say what to put it in or on."]
  # a refusal says what a slip was read as
  - text: recylce the bottles
    error: true
    answer: ["I don't see any bottles here", "(I read 'recylce' as 'recycle')"]
  # three-letter slips; the note is said once, by the step that is left of a folded pick
  - text: take the cup from the counter adn put it in the dishwasher
    intent: put
    goal: (in Cup81 Dishwasher30)
    answer: ["(I read 'adn' as 'and')"]
  - text: bring me teh milk
    intent: bring
    goal: bring CowsMilk-Product101
  # "thn" is one slip from "then" and from "than": the one that reads
  - text: bring me the milk thn the cheese
    steps: [bring, bring]
    answer: ["(I read 'thn' as 'then')"]
