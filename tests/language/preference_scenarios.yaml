# Preference scenarios for `homekb prefer`: example placements and the receptacle each
# new object must go to by the most specific category that explains the examples.
# Written for tests/language/test_prefer.py and bench/bench_language.py.
scenarios:
  - name: kitchen (the issue's example)
    receptacles: [upper cabinet, drawer, shelf]
    examples:
      - [mug, upper cabinet]
      - [plate, upper cabinet]
      - [fork, drawer]
      - [spoon, drawer]
      - [shampoo, shelf]
    expect:
      bowl: upper cabinet
      knife: drawer
      ladle: drawer
      conditioner: shelf
      saucer: upper cabinet
      teaspoon: drawer
      wine glass: upper cabinet
      toothbrush: shelf
  - name: fridge and pantry
    receptacles: [fridge, pantry shelf]
    examples:
      - [milk, fridge]
      - [cheese, fridge]
      - [pasta, pantry shelf]
      - [rice, pantry shelf]
    expect:
      yogurt: fridge
      butter: fridge
      sugar: pantry shelf
      flour: pantry shelf
      crackers: pantry shelf
  - name: tools and stationery
    receptacles: [toolbox, desk drawer]
    examples:
      - [hammer, toolbox]
      - [screwdriver, toolbox]
      - [pen, desk drawer]
    expect:
      wrench: toolbox
      pliers: toolbox
      pencil: desk drawer
      marker: desk drawer
  - name: playroom
    receptacles: [toy box, bookshelf]
    examples:
      - [teddy bear, toy box]
      - [lego, toy box]
      - [book, bookshelf]
    expect:
      doll: toy box
      football: toy box
      toy car: toy box
      magazine: bookshelf
      newspaper: bookshelf
  - name: crockery and glasses
    receptacles: [cutlery drawer, cupboard, glass cabinet]
    examples:
      - [fork, cutlery drawer]
      - [plate, cupboard]
      - [wine glass, glass cabinet]
    expect:
      teaspoon: cutlery drawer
      table knife: cutlery drawer
      bowl: cupboard
      tumbler: glass cabinet
      mug: glass cabinet
  - name: wardrobe and dresser
    receptacles: [wardrobe, dresser, shoe rack]
    examples:
      - [shirt, wardrobe]
      - [jacket, wardrobe]
      - [socks, dresser]
      - [sneakers, shoe rack]
    expect:
      boots: shoe rack
      pair of socks: dresser
      blouse: wardrobe
