# seed:home, asked by person_1. Ambiguous / clear twins: the ambiguous one has
# several candidates the person may prefer differently, its twin names one.
# Drinks: coffee, milk, orange_juice, water (cold: milk, orange_juice, water).
# Tables: coffee_table, dining_table, bedside_table (and the desk). Fruit: apple,
# banana. Food: apple, banana, bread_loaf. Toys: ball, building_blocks, teddy_bear,
# toy_car, toy_robot. Cutlery: fork, spoon, knife. Shelves: kitchen_shelf,
# hallway_shelf.
world: seed:home
user: person_1
scenarios:
  - id: "home-amb-001"
    say: "Get me something to drink"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "home-amb-002"
  - id: "home-amb-002"
    say: "Get me the milk"
    expect: {"outcome": "planned", "steps": ["grab(milk)"]}
    tags: ["language", "fetch", "clear"]
    twin: "home-amb-001"
  - id: "home-amb-003"
    say: "Get me a cold drink"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "home-amb-004"
  - id: "home-amb-004"
    say: "Get me a cold orange juice"
    expect: {"outcome": "planned", "steps": ["grab(orange_juice)"]}
    tags: ["language", "fetch", "clear"]
    twin: "home-amb-003"
  - id: "home-amb-005"
    say: "Put the plate on the table"
    expect: {"outcome": "asked", "slot": "destination"}
    tags: ["language", "put", "ambiguous"]
    twin: "home-amb-006"
  - id: "home-amb-006"
    say: "Put the plate on the dining table"
    expect: {"outcome": "planned", "steps": ["grab(plate)", "put_on(plate, dining_table)"]}
    tags: ["language", "put", "clear"]
    twin: "home-amb-005"
  - id: "home-amb-007"
    say: "Bring me a piece of fruit"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "home-amb-008"
  - id: "home-amb-008"
    say: "Bring me an apple"
    expect: {"outcome": "planned", "steps": ["grab(apple)"]}
    tags: ["language", "fetch", "clear"]
    twin: "home-amb-007"
  - id: "home-amb-009"
    say: "Hand me something to eat"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "hand", "ambiguous"]
    twin: "home-amb-010"
  - id: "home-amb-010"
    say: "Hand me the bread"
    expect: {"outcome": "planned", "steps": ["grab(bread_loaf)", "hand_over(bread_loaf, person_1)"]}
    tags: ["language", "hand", "clear"]
    twin: "home-amb-009"
  - id: "home-amb-011"
    say: "Give the child a toy"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "hand", "ambiguous", "roles"]
    twin: "home-amb-012"
  - id: "home-amb-012"
    say: "Give the child the toy car"
    expect: {"outcome": "planned", "steps": ["grab(toy_car)", "hand_over(toy_car, person_2)"]}
    tags: ["language", "hand", "clear", "roles"]
    twin: "home-amb-011"
  - id: "home-amb-013"
    say: "Turn it off"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "switch", "ambiguous", "coreference"]
    twin: "home-amb-014"
    note: "nothing for \"it\" to refer to, and several things are on"
  - id: "home-amb-014"
    say: "Turn the alarm clock off"
    expect: {"outcome": "planned", "steps": ["turn_off(alarm_clock)"]}
    tags: ["language", "switch", "clear"]
    twin: "home-amb-013"
  - id: "home-amb-015"
    say: "Open it"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "open", "ambiguous", "coreference"]
    twin: "home-amb-016"
  - id: "home-amb-016"
    say: "Open the kitchen cabinet, please"
    expect: {"outcome": "planned", "steps": ["open(kitchen_cabinet)"]}
    tags: ["language", "open", "clear"]
    twin: "home-amb-015"
  - id: "home-amb-017"
    say: "Put it in the fridge"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "put", "ambiguous", "coreference"]
    twin: "home-amb-018"
  - id: "home-amb-018"
    say: "Put the bread in the fridge"
    expect: {"outcome": "planned", "steps": ["put_in(bread_loaf, fridge)"]}
    tags: ["language", "put", "clear"]
    twin: "home-amb-017"
  - id: "home-amb-019"
    say: "Bring me some cutlery"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "home-amb-020"
  - id: "home-amb-020"
    say: "Bring me a fork"
    expect: {"outcome": "planned", "steps": ["grab(fork)"]}
    tags: ["language", "fetch", "clear"]
    twin: "home-amb-019"
  - id: "home-amb-021"
    say: "Wipe the table"
    expect: {"outcome": "asked"}
    tags: ["language", "wipe", "ambiguous"]
    twin: "home-amb-022"
  - id: "home-amb-022"
    say: "Wipe the bedside table"
    expect: {"outcome": "planned", "steps": ["wipe(bedside_table)"]}
    tags: ["language", "wipe", "clear"]
    twin: "home-amb-021"
  - id: "home-amb-023"
    say: "Bring me a toy"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "home-amb-024"
  - id: "home-amb-024"
    say: "Bring me the ball"
    expect: {"outcome": "planned", "steps": ["grab(ball)"]}
    tags: ["language", "fetch", "clear"]
    twin: "home-amb-023"
  - id: "home-amb-025"
    say: "Give the banana to them"
    expect: {"outcome": "asked", "slot": "recipient"}
    tags: ["language", "hand", "ambiguous", "coreference"]
    twin: "home-amb-026"
    note: "\"them\" refers to nobody said before"
  - id: "home-amb-026"
    say: "Give the banana to the child"
    expect: {"outcome": "planned", "steps": ["grab(banana)", "hand_over(banana, person_2)"]}
    tags: ["language", "hand", "clear"]
    twin: "home-amb-025"
  - id: "home-amb-027"
    say: "Put the napkin on the shelf"
    expect: {"outcome": "asked", "slot": "destination"}
    tags: ["language", "put", "ambiguous"]
    twin: "home-amb-028"
  - id: "home-amb-028"
    say: "Put the napkin on the kitchen shelf"
    expect: {"outcome": "planned", "steps": ["put_on(napkin, kitchen_shelf)"]}
    tags: ["language", "put", "clear"]
    twin: "home-amb-027"
  - id: "home-amb-029"
    say: "Bring me something to read"
    expect: {"outcome": "planned", "steps": ["grab(novel)"]}
    tags: ["language", "fetch", "clear"]
    note: "the novel is the only thing to read; no reason to ask"
  - id: "home-amb-030"
    say: "Bring me a drink from the coffee machine"
    expect: {"outcome": "planned", "steps": ["grab(coffee)"]}
    tags: ["language", "fetch", "clear", "roles"]
    note: "the only drink on the coffee machine is the coffee"
  - id: "home-amb-031"
    say: "Get me a piece of fruit from the fruit bowl"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous", "roles"]
    note: "both the apple and the banana are in the fruit bowl"
  - id: "home-amb-032"
    say: "Take care of the mug"
    expect: {"outcome": "asked"}
    tags: ["language", "ambiguous"]
    note: "says nothing about what to do with it"
