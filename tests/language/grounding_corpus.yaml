# Noun phrases and the ontology class each must ground to first (top-1).
# `expect` lists the acceptable classes (prefix:Local); `wordnet: true` marks phrases
# that need WordNet (wordnet-base) because the ontology has no name for them.
# Written for homekb's grounding tests and bench/bench_language.py.
phrases:
  # labels
  - {text: cup, expect: [knowrob:Cup]}
  - {text: mug, expect: [knowrob:DrinkingMug]}
  - {text: plate, expect: [knowrob:DinnerPlate]}
  - {text: bowl, expect: [knowrob:Bowl-Eating]}
  - {text: fork, expect: [knowrob:Fork-SilverwarePiece]}
  - {text: spoon, expect: [knowrob:Spoon]}
  - {text: ladle, expect: [homekb:Ladle]}
  - {text: shampoo, expect: [knowrob:Shampoo]}
  - {text: toothbrush, expect: [homekb:Toothbrush]}
  - {text: refrigerator, expect: [knowrob:Refrigerator]}
  - {text: dishwasher, expect: [knowrob:Dishwasher]}
  - {text: drawer, expect: [knowrob:Drawer]}
  - {text: sofa, expect: [knowrob:Sofa-PieceOfFurniture]}
  - {text: kitchen, expect: [knowrob:Kitchen]}
  - {text: living room, expect: [homekb:LivingRoom]}
  - {text: remote control, expect: [homekb:RemoteControl]}
  - {text: laptop, expect: [homekb:Laptop]}
  - {text: teddy bear, expect: [homekb:TeddyBear]}
  - {text: bottle, expect: [homekb:Bottle]}
  - {text: can, expect: [homekb:Can]}
  - {text: pouch, expect: [homekb:Pouch]}
  # other names (skos:altLabel)
  - {text: coffee mug, expect: [knowrob:DrinkingMug]}
  - {text: water bottle, expect: [knowrob:DrinkingBottle]}
  - {text: tennis ball, expect: [knowrob:Ball]}
  - {text: fridge, expect: [knowrob:Refrigerator]}
  - {text: couch, expect: [knowrob:Sofa-PieceOfFurniture]}
  - {text: tumbler, expect: [knowrob:DrinkingGlass]}
  - {text: cutlery, expect: [knowrob:FoodUtensil, knowrob:SilverwarePiece]}
  - {text: nightstand, expect: [knowrob:BedsideTable]}
  - {text: hoover, expect: [knowrob:VacuumCleaner]}
  - {text: tv remote, expect: [homekb:RemoteControl]}
  - {text: kitchen roll, expect: [knowrob:PaperTowel]}
  - {text: washing-up liquid, expect: [knowrob:DishwashingSoap]}
  - {text: t-shirt, expect: [homekb:Shirt]}
  - {text: saucepan, expect: [knowrob:StoveTopCookingPot]}
  - {text: smartphone, expect: [knowrob:CellularTelephone]}
  - {text: bin, expect: [homekb:Bin, knowrob:TrashContainer]}
  - {text: conditioner, expect: [knowrob:Shampoo]}
  - {text: dish drainer, expect: [homekb:DishRack]}
  - {text: bookcase, expect: [homekb:Bookshelf]}
  - {text: lounge, expect: [homekb:LivingRoom]}
  - {text: corridor, expect: [knowrob:Hallway]}
  # determiners, plurals and other inflections
  - {text: the cups, expect: [knowrob:Cup]}
  - {text: some knives, expect: [knowrob:Knife]}
  - {text: all the forks, expect: [knowrob:Fork-SilverwarePiece]}
  - {text: my glasses, expect: [homekb:Eyeglasses]}
  - {text: dishes, expect: [knowrob:FoodVessel, knowrob:DinnerPlate]}
  - {text: batteries, expect: [homekb:Battery]}
  - {text: spatulas, expect: [knowrob:Spatula]}
  - {text: the books, expect: [knowrob:BookCopy]}
  - {text: cans, expect: [homekb:Can]}
  - {text: bottles, expect: [homekb:Bottle]}
  - {text: pouches, expect: [homekb:Pouch]}
  - {text: children's room, expect: [homekb:ChildrensRoom]}
  - {text: my keys, expect: [homekb:Keys]}
  - {text: the shoes, expect: [homekb:Shoe, homekb:Footwear]}
  # compounds: the head noun decides
  - {text: golf ball, expect: [knowrob:Ball]}
  - {text: plastic cup, expect: [knowrob:Cup]}
  - {text: red cup, expect: [knowrob:Cup]}
  - {text: the big blue bowl, expect: [knowrob:Bowl-Eating]}
  - {text: an empty bottle, expect: [homekb:Bottle]}
  - {text: ceramic plate, expect: [knowrob:DinnerPlate]}
  - {text: paper towels, expect: [knowrob:PaperTowel]}
  - {text: kitchen knife, expect: [knowrob:Knife]}
  - {text: office chair, expect: [knowrob:Chair-PieceOfFurniture]}
  - {text: sofa chair, expect: [knowrob:Chair-PieceOfFurniture, homekb:Armchair]}
  - {text: top cabinet, expect: [knowrob:Cabinet-PieceOfFurniture, knowrob:Cupboard]}
  - {text: upper cabinet, expect: [knowrob:Cabinet-PieceOfFurniture, knowrob:Cupboard]}
  - {text: bottom drawer, expect: [knowrob:Drawer]}
  - {text: beer mug, expect: [knowrob:DrinkingMug]}
  - {text: soap bar, expect: [knowrob:Soap-Personal]}
  - {text: tissue box, expect: [knowrob:FacialTissue]}
  - {text: key chain, expect: [homekb:Keys]}
  # "X of Y"
  - {text: a cup of tea, expect: [knowrob:Tea-Beverage]}
  - {text: a glass of milk, expect: [knowrob:Milk, knowrob:CowsMilk-Product]}
  - {text: bottle of water, expect: [knowrob:Water]}
  - {text: a pair of scissors, expect: [knowrob:Scissors]}
  - {text: a box of cereal, expect: [knowrob:BreakfastCereal]}
  - {text: piece of paper, expect: [knowrob:SheetOfPaper]}
  # words the ontology lacks: WordNet
  - {text: frisbee, expect: [knowrob:Toy], wordnet: true}
  - {text: racquetball, expect: [knowrob:Ball], wordnet: true}
  - {text: antidepressant, expect: [homekb:Medicine], wordnet: true}
  - {text: washcloth, expect: [knowrob:ClothTowel, homekb:CleaningCloth], wordnet: true}
  - {text: dishtowel, expect: [homekb:CleaningCloth, knowrob:ClothTowel], wordnet: true}
  - {text: helmet, expect: [homekb:Clothing], wordnet: true}
  - {text: lobby, expect: [homekb:EntranceHall, knowrob:Hallway], wordnet: true}
  - {text: television room, expect: [homekb:LivingRoom, knowrob:RoomInAConstruction], wordnet: true}
  - {text: laxative, expect: [homekb:Medicine], wordnet: true}
  - {text: softball, expect: [knowrob:Ball], wordnet: true}
  - {text: skillet lid, expect: [knowrob:Skillet, homekb:Hat], wordnet: true}
  - {text: teapot, expect: [knowrob:StoveTopCookingPot, knowrob:CookingVessel], wordnet: true}
  - {text: washbowl, expect: [knowrob:Sink], wordnet: true}
  - {text: armoire, expect: [homekb:Wardrobe]}
  - {text: settee, expect: [knowrob:Sofa-PieceOfFurniture]}
  # unknown heads: the class it goes with (associated)
  - {text: toothbrush holder, expect: [homekb:Toothbrush]}
  - {text: knife block, expect: [knowrob:Knife]}
# phrases that must not ground to anything
unknown: [xyzzy, blorfle snazz, "", "the the"]
