# seed:home with nobody known to be asking: "me" cannot be grounded until the person
# says where they are; instructions that do not need "me" go ahead.
world: seed:home
scenarios:
  - id: "home-nouser-001"
    say: "Bring me the mug"
    expect: {"outcome": "asked"}
    tags: ["language", "fetch", "ambiguous"]
    note: "the robot does not know who or where \"me\" is"
  - id: "home-nouser-002"
    say: "Bring the novel"
    expect: {"outcome": "asked"}
    tags: ["language", "fetch", "ambiguous"]
    note: "no destination and no known person to bring it to"
  - id: "home-nouser-003"
    say: "Bring the novel"
    answers: ["bring it to me in the living room"]
    expect: {"outcome": "planned", "steps": ["grab(novel)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "home-nouser-004"
    say: "Bring me a drink"
    answers: ["the water, to me in the living room", "the water, to me in the living room"]
    expect: {"outcome": "planned", "steps": ["grab(water)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "home-nouser-005"
    say: "Put the mug on the coffee table"
    expect: {"outcome": "planned", "steps": ["grab(mug)", "put_on(mug, coffee_table)"]}
    tags: ["language", "put", "single", "clear"]
  - id: "home-nouser-006"
    say: "Give the teddy bear to the child"
    expect: {"outcome": "planned", "steps": ["hand_over(teddy_bear, person_2)"]}
    tags: ["language", "hand", "single", "clear"]
  - id: "home-nouser-007"
    say: "Give me the keys"
    answers: ["I'm person_1"]
    expect: {"outcome": "planned", "steps": ["hand_over(keys, person_1)"]}
    tags: ["language", "hand", "dialogue"]
  - id: "home-nouser-008"
    say: "Turn off the laptop"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop)"]}
    tags: ["language", "switch", "single", "clear"]
