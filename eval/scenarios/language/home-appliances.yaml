# seed:home, asked by person_1. Switching, opening / closing, heating, pressing,
# pushing / pulling. States: television off, laptop on, coffee machine on, kettle
# boiling, desk lamp off, alarm clock on, phone on, fridge / microwave / cabinet /
# drawer closed, toy box open.
world: seed:home
user: person_1
scenarios:
  - id: "home-appl-001"
    say: "Turn on the TV"
    expect: {"outcome": "planned", "steps": ["turn_on(television)"]}
    tags: ["language", "switch", "single"]
  - id: "home-appl-002"
    say: "switch the television on please"
    expect: {"outcome": "planned", "steps": ["turn_on(television)"]}
    tags: ["language", "switch", "single", "phrasing"]
    note: "split phrasal verb"
  - id: "home-appl-003"
    say: "Turn off the laptop"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop)"]}
    tags: ["language", "switch", "single"]
  - id: "home-appl-004"
    say: "Could you switch off the coffee maker"
    expect: {"outcome": "planned", "steps": ["turn_off(coffee_machine)"]}
    tags: ["language", "switch", "single", "phrasing"]
    note: "synonym"
  - id: "home-appl-005"
    say: "Turn the kettle off"
    expect: {"outcome": "planned", "steps": ["turn_off(kettle)"]}
    tags: ["language", "switch", "single"]
  - id: "home-appl-006"
    say: "Switch on the desk lamp"
    expect: {"outcome": "planned", "steps": ["turn_on(desk_lamp)"]}
    tags: ["language", "switch", "single"]
  - id: "home-appl-007"
    say: "Turn on the lamp"
    expect: {"outcome": "planned", "steps": ["turn_on(desk_lamp)"]}
    tags: ["language", "switch", "single", "clear"]
    note: "the desk lamp is the only lamp"
  - id: "home-appl-008"
    say: "Turn off the alarm clock"
    expect: {"outcome": "planned", "steps": ["turn_off(alarm_clock)"]}
    tags: ["language", "switch", "single"]
  - id: "home-appl-009"
    say: "Power off the phone"
    expect: {"outcome": "planned", "steps": ["turn_off(phone)"]}
    tags: ["language", "switch", "single", "phrasing"]
  - id: "home-appl-010"
    say: "Open the fridge"
    expect: {"outcome": "planned", "steps": ["open(fridge)"]}
    tags: ["language", "open", "single"]
  - id: "home-appl-011"
    say: "Open the fridge and then close it again"
    expect: {"outcome": "planned", "steps": ["open(fridge)", "close(fridge)"]}
    tags: ["language", "open", "close", "multi", "coreference"]
  - id: "home-appl-012"
    say: "Open the microwave"
    expect: {"outcome": "planned", "steps": ["open(microwave)"]}
    tags: ["language", "open", "single"]
  - id: "home-appl-013"
    say: "open the kitchen cabinet"
    expect: {"outcome": "planned", "steps": ["open(kitchen_cabinet)"]}
    tags: ["language", "open", "single", "phrasing"]
  - id: "home-appl-014"
    say: "Close the toy box"
    expect: {"outcome": "planned", "steps": ["close(toy_box)"]}
    tags: ["language", "close", "single"]
  - id: "home-appl-015"
    say: "Open the cutlery drawer"
    expect: {"outcome": "planned", "steps": ["open(cutlery_drawer)"]}
    tags: ["language", "open", "single"]
  - id: "home-appl-016"
    say: "Shut the lid of the toy box"
    expect: {"outcome": "planned", "steps": ["close(toy_box)"]}
    tags: ["language", "close", "single", "phrasing"]
  - id: "home-appl-017"
    say: "Heat the coffee in the microwave"
    expect: {"outcome": "planned", "steps": ["put_in(coffee, microwave)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "roles"]
  - id: "home-appl-018"
    say: "Warm up the milk"
    expect: {"outcome": "refused", "steps": ["grab(milk)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single"]
    note: "the carton never goes in the microwave: the milk is poured into a mug or bowl first; this full 1 L carton (1.05 kg) needs more than V_pour's 10 N to pour, so refused"
  - id: "home-appl-019"
    say: "Microwave the milk for 2 minutes"
    expect: {"outcome": "refused", "steps": ["grab(milk)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "roles"]
    note: "duration; poured into a mug first, never the carton heated; this full carton needs more than V_pour's 10 N to pour, so refused"
  - id: "home-appl-020"
    say: "Could you reheat the coffee for me in the microwaev"
    expect: {"outcome": "planned", "steps": ["put_in(coffee, microwave)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "phrasing"]
    note: "misspelling"
  - id: "home-appl-021"
    say: "Press the button on the toaster"
    expect: {"outcome": "planned", "steps": ["press(toaster)"]}
    tags: ["language", "press", "single"]
  - id: "home-appl-022"
    say: "Press the coffee machine's button"
    expect: {"outcome": "planned", "steps": ["press(coffee_machine)"]}
    tags: ["language", "press", "single", "phrasing"]
  - id: "home-appl-023"
    say: "Push the dining chair in"
    expect: {"outcome": "planned", "steps": ["push(dining_chair)"]}
    tags: ["language", "push", "single"]
  - id: "home-appl-024"
    say: "Pull the dining chair out for me"
    expect: {"outcome": "planned", "steps": ["pull(dining_chair)"]}
    tags: ["language", "pull", "single", "phrasing"]
  - id: "home-appl-025"
    say: "Turn the laptop off, then close it"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop)", "close(laptop)"]}
    tags: ["language", "switch", "close", "multi", "coreference"]
  - id: "home-appl-026"
    say: "Warm the orange juice up in the microwave for thirty seconds"
    expect: {"outcome": "refused", "steps": ["grab(orange_juice)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "roles", "phrasing"]
    note: "poured into a mug first, never the carton heated; this full 1 L carton needs more than V_pour's 10 N to pour, so refused"
  - id: "home-appl-027"
    say: "Switch the telly on"
    expect: {"outcome": "planned", "steps": ["turn_on(television)"]}
    tags: ["language", "switch", "single", "phrasing"]
    note: "synonym"
  - id: "home-appl-028"
    say: "Turn on the stove"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "switch", "single", "missing"]
    note: "there is no stove in this house"
  - id: "home-appl-029"
    say: "Open the window"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "open", "single", "missing"]
    note: "there is no window in this house's graph"
