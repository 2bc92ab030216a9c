# seed:home, asked by person_1 (a resident, in the living room). Bring / fetch / get,
# hand / give / pass, pick up: many phrasings. "Bring me" needs only the grab to be
# checked (where it is set down near the person is the planner's choice); "hand /
# give / pass me" must end in a hand_over to the person.
world: seed:home
user: person_1
scenarios:
  - id: "home-fetch-001"
    say: "Could you bring me the mug?"
    expect: {"outcome": "planned", "steps": ["grab(mug)"]}
    tags: ["language", "fetch", "single", "phrasing"]
  - id: "home-fetch-002"
    say: "Bring me the tv remote"
    expect: {"outcome": "planned", "steps": ["grab(tv_remote)"]}
    tags: ["language", "fetch", "single"]
  - id: "home-fetch-003"
    say: "Please fetch my phone"
    expect: {"outcome": "planned", "steps": ["grab(phone)"]}
    tags: ["language", "fetch", "single", "phrasing"]
  - id: "home-fetch-004"
    say: "get me the novel"
    expect: {"outcome": "planned", "steps": ["grab(novel)"]}
    tags: ["language", "fetch", "single", "phrasing"]
  - id: "home-fetch-005"
    say: "Can you grab me the TvRemote please"
    expect: {"outcome": "planned", "steps": ["grab(tv_remote)"]}
    tags: ["language", "fetch", "single", "phrasing"]
    note: "CamelCase name"
  - id: "home-fetch-006"
    say: "I'd like the banana, please"
    expect: {"outcome": "planned", "steps": ["grab(banana)"]}
    tags: ["language", "fetch", "single", "phrasing"]
    note: "an indirect request"
  - id: "home-fetch-007"
    say: "Bring me a book"
    expect: {"outcome": "planned", "steps": ["grab(novel)"]}
    tags: ["language", "fetch", "single", "clear"]
    note: "the novel is the only book in the house, so there is nothing to ask"
  - id: "home-fetch-008"
    say: "Get me a hot drink"
    expect: {"outcome": "planned", "steps": ["grab(coffee)"]}
    tags: ["language", "fetch", "single", "clear"]
    note: "coffee is the only hot drink (the milk, juice and water are cold)"
  - id: "home-fetch-009"
    say: "Hand me the keys"
    expect: {"outcome": "planned", "steps": ["grab(keys)", "hand_over(keys, person_1)"]}
    tags: ["language", "hand", "single"]
  - id: "home-fetch-010"
    say: "Give me the umbrella"
    expect: {"outcome": "planned", "steps": ["grab(umbrella)", "hand_over(umbrella, person_1)"]}
    tags: ["language", "hand", "single"]
  - id: "home-fetch-011"
    say: "Pass me the napkin, would you?"
    expect: {"outcome": "planned", "steps": ["hand_over(napkin, person_1)"]}
    tags: ["language", "hand", "single", "phrasing"]
  - id: "home-fetch-012"
    say: "Could you please just hand me the orange juice from the refrigerator"
    expect: {"outcome": "planned", "steps": ["open(fridge)", "grab(orange_juice)", "hand_over(orange_juice, person_1)"]}
    tags: ["language", "hand", "single", "roles", "phrasing"]
    note: "fillers, \"refrigerator\" for fridge, \"from\" names the source"
  - id: "home-fetch-013"
    say: "Give the teddy bear to the child"
    expect: {"outcome": "planned", "steps": ["grab(teddy_bear)", "hand_over(teddy_bear, person_2)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "home-fetch-014"
    say: "Give the toy robot to person_1"
    expect: {"outcome": "planned", "steps": ["grab(toy_robot)", "hand_over(toy_robot, person_1)"]}
    tags: ["language", "hand", "single", "roles"]
    note: "a recipient by name"
  - id: "home-fetch-015"
    say: "Take a banana to the kid in the bedroom"
    expect: {"outcome": "planned", "steps": ["grab(banana)", "hand_over(banana, person_2)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "home-fetch-016"
    say: "Bring me the keys from the hallway shelf"
    expect: {"outcome": "planned", "steps": ["grab(keys)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "home-fetch-017"
    say: "Fetch the spoon from the cutlery drawer for me"
    expect: {"outcome": "planned", "steps": ["open(cutlery_drawer)", "grab(spoon)"]}
    tags: ["language", "fetch", "single", "roles", "phrasing"]
  - id: "home-fetch-018"
    say: "Get me some water"
    expect: {"outcome": "planned", "steps": ["grab(water)"]}
    tags: ["language", "fetch", "single"]
  - id: "home-fetch-019"
    say: "Bring me the Orange Juice"
    expect: {"outcome": "planned", "steps": ["grab(orange_juice)"]}
    tags: ["language", "fetch", "single", "phrasing"]
  - id: "home-fetch-020"
    say: "Bring me teh mug"
    expect: {"outcome": "planned", "steps": ["grab(mug)"]}
    tags: ["language", "fetch", "single", "phrasing"]
    note: "misspelling"
  - id: "home-fetch-021"
    say: "Could you pls fetch the bananna"
    expect: {"outcome": "planned", "steps": ["grab(banana)"]}
    tags: ["language", "fetch", "single", "phrasing"]
    note: "misspellings"
  - id: "home-fetch-022"
    say: "Bring me the alarm clock from the bedroom, gently"
    expect: {"outcome": "planned", "steps": ["grab(alarm_clock)"]}
    tags: ["language", "fetch", "single", "roles"]
    note: "manner word"
  - id: "home-fetch-023"
    say: "Carefully bring me the vase"
    expect: {"outcome": "planned", "steps": ["grab(vase)"]}
    tags: ["language", "fetch", "single", "roles"]
    note: "the vase is full of water; carrying it carefully is fine"
  - id: "home-fetch-024"
    say: "Pick up the ball"
    expect: {"outcome": "planned", "steps": ["grab(ball)"]}
    tags: ["language", "pickup", "single"]
  - id: "home-fetch-025"
    say: "pick the teddy bear up off the floor"
    expect: {"outcome": "planned", "steps": ["grab(teddy_bear)"]}
    tags: ["language", "pickup", "single", "phrasing"]
    note: "split phrasal verb"
  - id: "home-fetch-026"
    say: "Pick up the building blocks"
    expect: {"outcome": "planned", "steps": ["grab(building_blocks)"]}
    tags: ["language", "pickup", "single", "phrasing"]
    note: "plural"
  - id: "home-fetch-027"
    say: "Bring me the cake"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "single", "missing"]
    note: "there is no cake in the house"
  - id: "home-fetch-028"
    say: "Get me a beer"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "single", "missing"]
    note: "there is no beer in the house"
  - id: "home-fetch-029"
    say: "Hand me the scissors"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "hand", "single", "missing"]
    note: "there are no scissors in the house"
  - id: "home-fetch-030"
    say: "Bring me the remote control"
    expect: {"outcome": "planned", "steps": ["grab(tv_remote)"]}
    tags: ["language", "fetch", "single", "phrasing"]
    note: "synonym"
  - id: "home-fetch-031"
    say: "Would you mind getting me the apple?"
    expect: {"outcome": "planned", "steps": ["grab(apple)"]}
    tags: ["language", "fetch", "single", "phrasing"]
  - id: "home-fetch-032"
    say: "Go get the serving tray for me"
    expect: {"outcome": "planned", "steps": ["grab(serving_tray)"]}
    tags: ["language", "fetch", "single", "phrasing"]
  - id: "home-fetch-033"
    say: "Bring my son the teddy bear"
    expect: {"outcome": "planned", "steps": ["grab(teddy_bear)", "hand_over(teddy_bear, person_2)"]}
    tags: ["language", "hand", "single", "roles"]
    note: "\"my son\" is the child, person_2, the only child in the house"
  - id: "home-fetch-034"
    say: "Could you pass the ball to my son, please"
    expect: {"outcome": "planned", "steps": ["hand_over(ball, person_2)"]}
    tags: ["language", "hand", "single", "roles", "phrasing"]
