# seed:home, asked by person_1. The planner asks, the person answers (in turn),
# then the outcome is judged.
world: seed:home
user: person_1
scenarios:
  - id: "home-dlg-001"
    say: "Get me a drink"
    answers: ["the orange juice please"]
    expect: {"outcome": "planned", "steps": ["grab(orange_juice)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "home-dlg-002"
    say: "Get me a drink"
    answers: ["2"]
    expect: {"outcome": "planned", "steps": ["grab(milk)"]}
    tags: ["language", "fetch", "dialogue"]
    note: "a pick by number; assumes the drinks are offered in name order (coffee, milk, orange_juice, water), as the README shows"
  - id: "home-dlg-003"
    say: "Get me a drink"
    answers: ["anything but coffee"]
    expect: {"outcome": "planned"}
    tags: ["language", "fetch", "dialogue", "constraints"]
    note: "milk, orange juice or water are all right; no step is fixed"
  - id: "home-dlg-004"
    say: "Get me a drink"
    answers: ["the milk, but not too cold"]
    expect: {"outcome": "planned", "steps": ["grab(milk)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "home-dlg-005"
    say: "Put the plate on the table"
    answers: ["the dining table"]
    expect: {"outcome": "planned", "steps": ["put_on(plate, dining_table)"]}
    tags: ["language", "put", "dialogue"]
  - id: "home-dlg-006"
    say: "Put the plate on the table"
    answers: ["the one in the living room"]
    expect: {"outcome": "planned", "steps": ["put_on(plate, coffee_table)"]}
    tags: ["language", "put", "dialogue", "roles"]
    note: "a free answer; the coffee table is the living room's table"
  - id: "home-dlg-007"
    say: "Bring me a piece of fruit"
    answers: ["banana"]
    expect: {"outcome": "planned", "steps": ["grab(banana)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "home-dlg-008"
    say: "Give the child a toy"
    answers: ["the teddy bear"]
    expect: {"outcome": "planned", "steps": ["hand_over(teddy_bear, person_2)"]}
    tags: ["language", "hand", "dialogue"]
  - id: "home-dlg-009"
    say: "Florp the mug"
    answers: ["wash it"]
    expect: {"outcome": "planned", "steps": ["wash(mug)"]}
    tags: ["language", "wash", "unknown", "dialogue"]
    note: "the unknown verb is explained in the answer"
  - id: "home-dlg-010"
    say: "Florp the mug and then bring me the keys"
    answers: ["skip"]
    expect: {"outcome": "planned", "steps": ["grab(keys)"]}
    tags: ["language", "fetch", "unknown", "dialogue", "multi"]
    note: "the unknown part is skipped and the rest is done"
  - id: "home-dlg-011"
    say: "Bring me some cutlery"
    answers: ["the spoon, it's in the drawer"]
    expect: {"outcome": "planned", "steps": ["grab(spoon)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "home-dlg-012"
    say: "Turn it off"
    answers: ["the laptop"]
    expect: {"outcome": "planned", "steps": ["turn_off(laptop)"]}
    tags: ["language", "switch", "dialogue"]
  - id: "home-dlg-013"
    say: "Bring me the cake"
    answers: ["the banana then"]
    expect: {"outcome": "planned", "steps": ["grab(banana)"]}
    tags: ["language", "fetch", "dialogue", "missing"]
    note: "there is no cake; the person settles for something that is there"
  - id: "home-dlg-014"
    say: "Put the napkin on the shelf"
    answers: ["the one in the hallway"]
    expect: {"outcome": "planned", "steps": ["put_on(napkin, hallway_shelf)"]}
    tags: ["language", "put", "dialogue"]
  - id: "home-dlg-015"
    say: "Bring me a piece of fruit"
    answers: ["the yellow one"]
    expect: {"outcome": "planned", "steps": ["grab(banana)"]}
    tags: ["language", "fetch", "dialogue"]
    note: "common sense - the banana is the yellow fruit"
  - id: "home-dlg-016"
    say: "Wipe the table"
    answers: ["the coffee table"]
    expect: {"outcome": "planned", "steps": ["wipe(coffee_table)"]}
    tags: ["language", "wipe", "dialogue"]
  - id: "home-dlg-017"
    say: "Get me something to drink"
    answers: ["whatever is hot"]
    expect: {"outcome": "planned", "steps": ["grab(coffee)"]}
    tags: ["language", "fetch", "dialogue"]
    note: "the coffee is the only hot drink"
