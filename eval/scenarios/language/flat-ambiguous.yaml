# flat (inventory), asked by alex. Ambiguous / clear twins and dialogue answers.
# Drinks: milk, orange_juice, beer, soda, coffee, tea (fizzy: soda, beer). Tables:
# kitchen_table, coffee_table, desk, nightstand (and the counter). Fruit: apple,
# banana, grapes. To read: book, newspaper. Toys: ball, toy_car, teddy_bear,
# marbles. Sinks: sink (kitchen), bathroom_sink. Sockets: power_outlet, power_strip.
world: flat
user: alex
scenarios:
  - id: "flat-amb-001"
    say: "Bring me a drink"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "flat-amb-002"
  - id: "flat-amb-002"
    say: "Bring me the soda"
    expect: {"outcome": "planned", "steps": ["grab(soda)"]}
    tags: ["language", "fetch", "clear"]
    twin: "flat-amb-001"
  - id: "flat-amb-003"
    say: "Get me a fizzy drink"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "flat-amb-004"
  - id: "flat-amb-004"
    say: "Get me the beer"
    expect: {"outcome": "planned", "steps": ["grab(beer)"]}
    tags: ["language", "fetch", "clear"]
    twin: "flat-amb-003"
  - id: "flat-amb-005"
    say: "Put the book on the table"
    expect: {"outcome": "asked", "slot": "destination"}
    tags: ["language", "put", "ambiguous"]
    twin: "flat-amb-006"
  - id: "flat-amb-006"
    say: "Put the book on the kitchen table"
    expect: {"outcome": "planned", "steps": ["put_on(book, kitchen_table)"]}
    tags: ["language", "put", "clear"]
    twin: "flat-amb-005"
  - id: "flat-amb-007"
    say: "Bring me some fruit"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "flat-amb-008"
  - id: "flat-amb-008"
    say: "Bring me the grapes"
    expect: {"outcome": "planned", "steps": ["grab(grapes)"]}
    tags: ["language", "fetch", "clear", "phrasing"]
    twin: "flat-amb-007"
  - id: "flat-amb-009"
    say: "Take a toy to Mia"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "hand", "ambiguous", "roles"]
    twin: "flat-amb-010"
  - id: "flat-amb-010"
    say: "Take the toy car to Mia"
    expect: {"outcome": "planned", "steps": ["grab(toy_car)", "hand_over(toy_car, mia)"]}
    tags: ["language", "hand", "clear", "roles"]
    twin: "flat-amb-009"
  - id: "flat-amb-011"
    say: "Plug it in"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "plug", "ambiguous", "coreference"]
    twin: "flat-amb-012"
  - id: "flat-amb-012"
    say: "Plug the space heater into the wall socket"
    expect: {"outcome": "planned", "steps": ["plug_in(space_heater, power_outlet)"]}
    tags: ["language", "plug", "clear", "roles"]
    twin: "flat-amb-011"
  - id: "flat-amb-013"
    say: "Get me something to read"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "flat-amb-014"
  - id: "flat-amb-014"
    say: "Get me the newspaper"
    expect: {"outcome": "planned", "steps": ["grab(newspaper)"]}
    tags: ["language", "fetch", "clear"]
    twin: "flat-amb-013"
  - id: "flat-amb-015"
    say: "Put the tea on the table"
    expect: {"outcome": "asked", "slot": "destination"}
    tags: ["language", "put", "ambiguous"]
    twin: "flat-amb-016"
  - id: "flat-amb-016"
    say: "Put the tea on the desk"
    expect: {"outcome": "planned", "steps": ["put_on(tea, desk)"]}
    tags: ["language", "put", "clear"]
    twin: "flat-amb-015"
  - id: "flat-amb-017"
    say: "Clean the sink"
    expect: {"outcome": "asked"}
    tags: ["language", "wipe", "ambiguous"]
    twin: "flat-amb-018"
  - id: "flat-amb-018"
    say: "Clean the bathroom sink"
    expect: {"outcome": "planned", "steps": ["wipe(bathroom_sink)"]}
    tags: ["language", "wipe", "clear"]
    twin: "flat-amb-017"
  - id: "flat-amb-019"
    say: "Bring me some juice"
    expect: {"outcome": "planned", "steps": ["grab(orange_juice)"]}
    tags: ["language", "fetch", "clear"]
    note: "the orange juice is the only juice"
  - id: "flat-amb-020"
    say: "Turn on the lamp"
    expect: {"outcome": "planned", "steps": ["turn_on(floor_lamp)"]}
    tags: ["language", "switch", "clear"]
    note: "the floor lamp is the only lamp"
  - id: "flat-amb-021"
    say: "Give it to her"
    expect: {"outcome": "asked"}
    tags: ["language", "hand", "ambiguous", "coreference"]
    twin: "flat-amb-022"
  - id: "flat-amb-022"
    say: "Give the teddy bear to Mia"
    expect: {"outcome": "planned", "steps": ["hand_over(teddy_bear, mia)"]}
    tags: ["language", "hand", "clear"]
    twin: "flat-amb-021"
  - id: "flat-dlg-001"
    say: "Bring me a drink"
    answers: ["anything but coffee"]
    expect: {"outcome": "planned"}
    tags: ["language", "fetch", "dialogue", "constraints"]
    note: "any drink but the coffee will do; no step is fixed"
  - id: "flat-dlg-002"
    say: "Bring me a drink"
    answers: ["the soda please"]
    expect: {"outcome": "planned", "steps": ["grab(soda)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "flat-dlg-003"
    say: "Put the book on the table"
    answers: ["the one in the kitchen"]
    expect: {"outcome": "planned", "steps": ["put_on(book, kitchen_table)"]}
    tags: ["language", "put", "dialogue", "roles"]
    note: "a free answer; the kitchen table (the counter is not a table to most people)"
  - id: "flat-dlg-004"
    say: "Bring me some fruit"
    answers: ["grapes"]
    expect: {"outcome": "planned", "steps": ["grab(grapes)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "flat-dlg-005"
    say: "Take a toy to Mia"
    answers: ["the teddy"]
    expect: {"outcome": "planned", "steps": ["hand_over(teddy_bear, mia)"]}
    tags: ["language", "hand", "dialogue"]
  - id: "flat-dlg-006"
    say: "Get me something to read"
    answers: ["the newspaper"]
    expect: {"outcome": "planned", "steps": ["grab(newspaper)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "flat-dlg-007"
    say: "Clean the sink"
    answers: ["the kitchen one"]
    expect: {"outcome": "planned", "steps": ["wipe(sink)"]}
    tags: ["language", "wipe", "dialogue"]
  - id: "flat-dlg-008"
    say: "Plug it in"
    answers: ["the laptop, into the wall socket", "the wall socket"]
    expect: {"outcome": "planned", "steps": ["plug_in(laptop, power_outlet)"]}
    tags: ["language", "plug", "dialogue"]
  - id: "flat-dlg-009"
    say: "Get me a fizzy drink"
    answers: ["1"]
    expect: {"outcome": "planned", "steps": ["grab(beer)"]}
    tags: ["language", "fetch", "dialogue"]
    note: "a pick by number; assumes the options come in name order (beer, soda)"
  - id: "flat-dlg-010"
    say: "Put the tea on the table"
    answers: ["the one by the bed"]
    expect: {"outcome": "planned", "steps": ["put_on(tea, nightstand)"]}
    tags: ["language", "put", "dialogue", "roles"]
