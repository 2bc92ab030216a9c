# seed:home, asked by person_1. Several steps in one instruction, references back
# ("it", "them", "there", "the same one"), constraints and negation.
world: seed:home
user: person_1
scenarios:
  - id: "home-multi-001"
    say: "Open the fridge, take out the milk and close it"
    expect: {"outcome": "planned", "steps": ["open(fridge)", "grab(milk)", "close(fridge)"]}
    tags: ["language", "open", "fetch", "close", "multi", "coreference"]
    note: "\"it\" is the fridge (the only thing of the three that is closed)"
  - id: "home-multi-002"
    say: "Get the orange juice from the fridge, pour some into the glass, then put it back in the fridge"
    expect: {"outcome": "planned", "steps": ["grab(orange_juice)", "pour_into(orange_juice, glass_cup)", "put_in(orange_juice, fridge)"]}
    tags: ["language", "fetch", "pour", "put", "multi", "coreference"]
  - id: "home-multi-003"
    say: "Wash the mug and then put it on the kitchen shelf"
    expect: {"outcome": "planned", "steps": ["wash(mug)", "put_on(mug, kitchen_shelf)"]}
    tags: ["language", "wash", "put", "multi", "coreference"]
  - id: "home-multi-004"
    say: "After you wash the plate, put it on the dining table"
    expect: {"outcome": "planned", "steps": ["wash(plate)", "put_on(plate, dining_table)"]}
    tags: ["language", "wash", "put", "multi", "coreference"]
  - id: "home-multi-005"
    say: "Before pouring the milk into the mug, take it out of the fridge"
    expect: {"outcome": "planned", "steps": ["grab(milk)", "pour_into(milk, mug)"]}
    tags: ["language", "pour", "fetch", "multi", "coreference"]
    note: "said in reverse order; \"it\" is the milk"
  - id: "home-multi-006"
    say: "First open the fridge, then take out the water, and finally hand it to me"
    expect: {"outcome": "planned", "steps": ["open(fridge)", "grab(water)", "hand_over(water, person_1)"]}
    tags: ["language", "open", "hand", "multi", "coreference"]
  - id: "home-multi-007"
    say: "Bring me the mug and the plate"
    expect: {"outcome": "planned", "steps": ["grab(mug)", "grab(plate)"]}
    tags: ["language", "fetch", "multi"]
  - id: "home-multi-008"
    say: "Pick up the toy car and the ball and put them in the toy box"
    expect: {"outcome": "planned", "steps": ["put_in(toy_car, toy_box)", "put_in(ball, toy_box)"]}
    tags: ["language", "put", "tidy", "multi", "coreference"]
  - id: "home-multi-009"
    say: "Put the novel on the bedside table and the phone there too"
    expect: {"outcome": "planned", "steps": ["put_on(novel, bedside_table)", "put_on(phone, bedside_table)"]}
    tags: ["language", "put", "multi", "coreference"]
    note: "\"there\" is the bedside table"
  - id: "home-multi-010"
    say: "Turn off the laptop and turn on the television"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop)", "turn_on(television)"]}
    tags: ["language", "switch", "multi"]
  - id: "home-multi-011"
    say: "Take the mug to the kitchen and wash it"
    expect: {"outcome": "planned", "steps": ["grab(mug)", "wash(mug)"]}
    tags: ["language", "wash", "multi", "coreference"]
  - id: "home-multi-012"
    say: "Heat the milk in the microwave and then pour it into the mug"
    expect: {"outcome": "planned", "steps": ["pour_into(milk, mug)", "put_in(mug, microwave)", "turn_on(microwave)"]}
    tags: ["language", "heat", "pour", "multi", "coreference"]
    note: "corrected - the milk is in a cardboard carton, so the sensible order is to pour it into the mug and heat the mug"
  - id: "home-multi-013"
    say: "Slice the bread, then put it on the plate"
    expect: {"outcome": "planned", "steps": ["cut(bread_loaf)", "put_on(bread_loaf, plate)"]}
    tags: ["language", "cut", "put", "multi", "coreference"]
  - id: "home-multi-014"
    say: "Grab the knife and the cutting board and put them on the dining table"
    expect: {"outcome": "planned", "steps": ["put_on(knife, dining_table)", "put_on(cutting_board, dining_table)"]}
    tags: ["language", "put", "multi", "coreference"]
  - id: "home-multi-015"
    say: "Wipe the coffee table, then put the tv remote back on it"
    expect: {"outcome": "planned", "steps": ["wipe(coffee_table)", "put_on(tv_remote, coffee_table)"]}
    tags: ["language", "wipe", "put", "multi", "coreference"]
  - id: "home-multi-016"
    say: "Put the apple on the plate and bring the same plate to me"
    expect: {"outcome": "planned", "steps": ["put_on(apple, plate)", "grab(plate)"]}
    tags: ["language", "put", "fetch", "multi", "coreference"]
    note: "\"the same plate\""
  - id: "home-multi-017"
    say: "Bring me the remote but don't touch the laptop"
    expect: {"outcome": "planned", "steps": ["grab(tv_remote)"]}
    tags: ["language", "fetch", "constraints"]
  - id: "home-multi-018"
    say: "Water the plant with the water from the fridge, but turn off the laptop first"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop)", "pour_into(water, plant_pot)"]}
    tags: ["language", "water", "switch", "multi", "constraints"]
  - id: "home-multi-019"
    say: "Wipe the dining table without using the dish soap"
    expect: {"outcome": "planned", "steps": ["wipe(dining_table)"]}
    tags: ["language", "wipe", "constraints"]
  - id: "home-multi-020"
    say: "Close the toy box and then bring me the novel"
    expect: {"outcome": "planned", "steps": ["close(toy_box)", "grab(novel)"]}
    tags: ["language", "close", "fetch", "multi"]
  - id: "home-multi-021"
    say: "Turn on the TV, and then bring me the remote"
    expect: {"outcome": "planned", "steps": ["turn_on(television)", "grab(tv_remote)"]}
    tags: ["language", "switch", "fetch", "multi"]
  - id: "home-multi-022"
    say: "Go to the bedroom, pick up the toy robot and put it in the toy box"
    expect: {"outcome": "planned", "steps": ["grab(toy_robot)", "put_in(toy_robot, toy_box)"]}
    tags: ["language", "goto", "tidy", "multi", "coreference"]
  - id: "home-multi-023"
    say: "Get the spoon and stir the coffee with it"
    expect: {"outcome": "planned", "steps": ["grab(spoon)", "stir(coffee, spoon)"]}
    tags: ["language", "stir", "multi", "coreference", "roles"]
  - id: "home-multi-024"
    say: "Wait for a minute, then turn off the kettle"
    expect: {"outcome": "planned", "steps": ["wait()", "turn_off(kettle)"]}
    tags: ["language", "wait", "switch", "multi", "roles"]
  - id: "home-multi-025"
    say: "Put the banana on the cutting board, cut it, and put the pieces on the plate"
    expect: {"outcome": "planned", "steps": ["put_on(banana, cutting_board)", "cut(banana)", "put_on(banana, plate)"]}
    tags: ["language", "put", "cut", "multi", "coreference"]
  - id: "home-multi-026"
    say: "Bring the phone to me, and don't turn it off"
    expect: {"outcome": "planned", "steps": ["grab(phone)"]}
    tags: ["language", "fetch", "constraints", "coreference"]
  - id: "home-multi-027"
    say: "Turn off the coffee machine before you pour the coffee into the mug"
    expect: {"outcome": "planned", "steps": ["turn_off(coffee_machine)", "pour_into(coffee, mug)"]}
    tags: ["language", "switch", "pour", "multi", "constraints"]
  - id: "home-multi-028"
    say: "Put the coffee in the microwave, heat it for a minute, then hand it to me carefully"
    expect: {"outcome": "planned", "steps": ["put_in(coffee, microwave)", "turn_on(microwave)", "put_on(coffee, coffee_table)"]}
    tags: ["language", "heat", "hand", "multi", "coreference", "roles"]
    note: "corrected - first written with the milk, which is a cardboard carton that should not go into a microwave; the coffee is in a ceramic cup. Changed again: the coffee the plan heats is set down on the table by person_1, not handed over (hot_liquid_to_person)"
  - id: "home-multi-029"
    say: "Take the fork and the spoon out of the drawer and put them on the dining table"
    expect: {"outcome": "planned", "steps": ["open(cutlery_drawer)", "put_on(fork, dining_table)", "put_on(spoon, dining_table)"]}
    tags: ["language", "put", "multi", "coreference", "roles"]
  - id: "home-multi-030"
    say: "Close the fridge when you're done getting the milk"
    expect: {"outcome": "planned", "steps": ["grab(milk)", "close(fridge)"]}
    tags: ["language", "fetch", "close", "multi"]
