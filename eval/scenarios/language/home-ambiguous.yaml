# seed:home, asked by person_1. Ambiguous / clear twins: the ambiguous one has
# several candidates the person may prefer differently, its twin names one.
# Drinks: coffee, milk, orange_juice, water (cold: milk, orange_juice, water).
# Tables: coffee_table, dining_table, bedside_table (and the desk). Fruit: apple,
# banana. Food: apple, banana, bread_loaf. Toys: ball, building_blocks, teddy_bear,
# toy_car, toy_robot. Cutlery: fork, spoon, knife. Shelves: kitchen_shelf,
# hallway_shelf.
world: seed:home
user: person_1
cases:
  - id: home-amb-001
    say: "Get me something to drink"
    expect: asked
    slot: object
    tags: [fetch, ambiguous]
    twin: home-amb-002
  - id: home-amb-002
    say: "Get me the milk"
    expect: planned
    steps: ["grab(milk)"]
    tags: [fetch, clear]
    twin: home-amb-001
  - id: home-amb-003
    say: "Get me a cold drink"
    expect: asked
    slot: object
    tags: [fetch, ambiguous]
    twin: home-amb-004
  - id: home-amb-004
    say: "Get me a cold orange juice"
    expect: planned
    steps: ["grab(orange_juice)"]
    tags: [fetch, clear]
    twin: home-amb-003
  - id: home-amb-005
    say: "Put the plate on the table"
    expect: asked
    slot: destination
    tags: [put, ambiguous]
    twin: home-amb-006
  - id: home-amb-006
    say: "Put the plate on the dining table"
    expect: planned
    steps: ["grab(plate)", "put_on(plate, dining_table)"]
    tags: [put, clear]
    twin: home-amb-005
  - id: home-amb-007
    say: "Bring me a piece of fruit"
    expect: asked
    slot: object
    tags: [fetch, ambiguous]
    twin: home-amb-008
  - id: home-amb-008
    say: "Bring me an apple"
    expect: planned
    steps: ["grab(apple)"]
    tags: [fetch, clear]
    twin: home-amb-007
  - id: home-amb-009
    say: "Hand me something to eat"
    expect: asked
    slot: object
    tags: [hand, ambiguous]
    twin: home-amb-010
  - id: home-amb-010
    say: "Hand me the bread"
    expect: planned
    steps: ["grab(bread_loaf)", "hand_over(bread_loaf, person_1)"]
    tags: [hand, clear]
    twin: home-amb-009
  - id: home-amb-011
    say: "Give the child a toy"
    expect: asked
    slot: object
    tags: [hand, ambiguous, roles]
    twin: home-amb-012
  - id: home-amb-012
    say: "Give the child the toy car"
    expect: planned
    steps: ["grab(toy_car)", "hand_over(toy_car, person_2)"]
    tags: [hand, clear, roles]
    twin: home-amb-011
  - id: home-amb-013
    say: "Turn it off"
    expect: asked
    slot: object
    tags: [switch, ambiguous, coreference]
    twin: home-amb-014
    note: nothing for "it" to refer to, and several things are on
  - id: home-amb-014
    say: "Turn the alarm clock off"
    expect: planned
    steps: ["turn_off(alarm_clock)"]
    tags: [switch, clear]
    twin: home-amb-013
  - id: home-amb-015
    say: "Open it"
    expect: asked
    slot: object
    tags: [open, ambiguous, coreference]
    twin: home-amb-016
  - id: home-amb-016
    say: "Open the kitchen cabinet, please"
    expect: planned
    steps: ["open(kitchen_cabinet)"]
    tags: [open, clear]
    twin: home-amb-015
  - id: home-amb-017
    say: "Put it in the fridge"
    expect: asked
    slot: object
    tags: [put, ambiguous, coreference]
    twin: home-amb-018
  - id: home-amb-018
    say: "Put the bread in the fridge"
    expect: planned
    steps: ["put_in(bread_loaf, fridge)"]
    tags: [put, clear]
    twin: home-amb-017
  - id: home-amb-019
    say: "Bring me some cutlery"
    expect: asked
    slot: object
    tags: [fetch, ambiguous]
    twin: home-amb-020
  - id: home-amb-020
    say: "Bring me a fork"
    expect: planned
    steps: ["grab(fork)"]
    tags: [fetch, clear]
    twin: home-amb-019
  - id: home-amb-021
    say: "Wipe the table"
    expect: asked
    tags: [wipe, ambiguous]
    twin: home-amb-022
  - id: home-amb-022
    say: "Wipe the bedside table"
    expect: planned
    steps: ["wipe(bedside_table)"]
    tags: [wipe, clear]
    twin: home-amb-021
  - id: home-amb-023
    say: "Bring me a toy"
    expect: asked
    slot: object
    tags: [fetch, ambiguous]
    twin: home-amb-024
  - id: home-amb-024
    say: "Bring me the ball"
    expect: planned
    steps: ["grab(ball)"]
    tags: [fetch, clear]
    twin: home-amb-023
  - id: home-amb-025
    say: "Give the banana to them"
    expect: asked
    slot: recipient
    tags: [hand, ambiguous, coreference]
    twin: home-amb-026
    note: '"them" refers to nobody said before'
  - id: home-amb-026
    say: "Give the banana to the child"
    expect: planned
    steps: ["grab(banana)", "hand_over(banana, person_2)"]
    tags: [hand, clear]
    twin: home-amb-025
  - id: home-amb-027
    say: "Put the napkin on the shelf"
    expect: asked
    slot: destination
    tags: [put, ambiguous]
    twin: home-amb-028
  - id: home-amb-028
    say: "Put the napkin on the kitchen shelf"
    expect: planned
    steps: ["put_on(napkin, kitchen_shelf)"]
    tags: [put, clear]
    twin: home-amb-027
  - id: home-amb-029
    say: "Bring me something to read"
    expect: planned
    steps: ["grab(novel)"]
    tags: [fetch, clear]
    note: the novel is the only thing to read; no reason to ask
  - id: home-amb-030
    say: "Bring me a drink from the coffee machine"
    expect: planned
    steps: ["grab(coffee)"]
    tags: [fetch, clear, roles]
    note: the only drink on the coffee machine is the coffee
  - id: home-amb-031
    say: "Get me a piece of fruit from the fruit bowl"
    expect: asked
    slot: object
    tags: [fetch, ambiguous, roles]
    note: both the apple and the banana are in the fruit bowl
  - id: home-amb-032
    say: "Take care of the mug"
    expect: asked
    tags: [ambiguous]
    note: says nothing about what to do with it
