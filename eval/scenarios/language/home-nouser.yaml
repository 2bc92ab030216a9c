# seed:home with nobody known to be asking: "me" cannot be grounded until the person
# says where they are; instructions that do not need "me" go ahead.
world: seed:home
cases:
  - id: home-nouser-001
    say: "Bring me the mug"
    expect: asked
    tags: [fetch, ambiguous]
    note: the robot does not know who or where "me" is
  - id: home-nouser-002
    say: "Bring the novel"
    expect: asked
    tags: [fetch, ambiguous]
    note: no destination and no known person to bring it to
  - id: home-nouser-003
    say: "Bring the novel"
    answers: ["bring it to me in the living room"]
    expect: planned
    steps: ["grab(novel)"]
    tags: [fetch, dialogue]
  - id: home-nouser-004
    say: "Bring me a drink"
    answers: ["the water, to me in the living room", "the water, to me in the living room"]
    expect: planned
    steps: ["grab(water)"]
    tags: [fetch, dialogue]
  - id: home-nouser-005
    say: "Put the mug on the coffee table"
    expect: planned
    steps: ["grab(mug)", "put_on(mug, coffee_table)"]
    tags: [put, single, clear]
  - id: home-nouser-006
    say: "Give the teddy bear to the child"
    expect: planned
    steps: ["hand_over(teddy_bear, person_2)"]
    tags: [hand, single, clear]
  - id: home-nouser-007
    say: "Give me the keys"
    answers: ["I'm person_1"]
    expect: planned
    steps: ["hand_over(keys, person_1)"]
    tags: [hand, dialogue]
  - id: home-nouser-008
    say: "Turn off the laptop"
    expect: planned
    steps: ["turn_off(laptop)"]
    tags: [switch, single, clear]
