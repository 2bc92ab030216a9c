# seed:home, asked by person_1. Pour, cut, wash, wipe, throw away, stir, empty,
# water, find, go to, leave, wait.
world: seed:home
user: person_1
scenarios:
  - id: "home-kitchen-001"
    say: "Pour the milk into the mug"
    expect: {"outcome": "planned", "steps": ["grab(milk)", "pour_into(milk, mug)"]}
    tags: ["language", "pour", "single", "roles"]
  - id: "home-kitchen-002"
    say: "Pour me a glass of orange juice"
    expect: {"outcome": "planned", "steps": ["pour_into(orange_juice, glass_cup)"]}
    tags: ["language", "pour", "single", "phrasing"]
  - id: "home-kitchen-003"
    say: "pour some water into the bowl"
    expect: {"outcome": "planned", "steps": ["pour_into(water, bowl)"]}
    tags: ["language", "pour", "single"]
  - id: "home-kitchen-004"
    say: "Pour the coffee into the glass"
    expect: {"outcome": "planned", "steps": ["pour_into(coffee, glass_cup)"]}
    tags: ["language", "pour", "single"]
  - id: "home-kitchen-005"
    say: "Slice the bread"
    expect: {"outcome": "planned", "steps": ["cut(bread_loaf)"]}
    tags: ["language", "cut", "single"]
  - id: "home-kitchen-006"
    say: "Cut the apple"
    expect: {"outcome": "planned", "steps": ["cut(apple)"]}
    tags: ["language", "cut", "single"]
  - id: "home-kitchen-007"
    say: "Chop the banana on the cutting board"
    expect: {"outcome": "planned", "steps": ["put_on(banana, cutting_board)", "cut(banana)"]}
    tags: ["language", "cut", "single", "roles"]
  - id: "home-kitchen-008"
    say: "Cut the bread with the knife"
    expect: {"outcome": "planned", "steps": ["grab(knife)", "cut(bread_loaf)"]}
    tags: ["language", "cut", "single", "roles"]
    note: "instrument"
  - id: "home-kitchen-009"
    say: "Peel the banana"
    expect: {"outcome": "planned", "steps": ["cut(banana)"]}
    tags: ["language", "cut", "single", "phrasing"]
    note: "there is no peel primitive; peeling is done with cut"
  - id: "home-kitchen-010"
    say: "Wash the mug"
    expect: {"outcome": "planned", "steps": ["grab(mug)", "wash(mug)"]}
    tags: ["language", "wash", "single"]
  - id: "home-kitchen-011"
    say: "rinse the glass"
    expect: {"outcome": "planned", "steps": ["wash(glass_cup)"]}
    tags: ["language", "wash", "single", "phrasing"]
  - id: "home-kitchen-012"
    say: "Wash the plate, the bowl and the spoon"
    expect: {"outcome": "planned", "steps": ["wash(plate)", "wash(bowl)", "wash(spoon)"]}
    tags: ["language", "wash", "multi"]
  - id: "home-kitchen-013"
    say: "Wipe the dining table"
    expect: {"outcome": "planned", "steps": ["wipe(dining_table)"]}
    tags: ["language", "wipe", "single"]
  - id: "home-kitchen-014"
    say: "Wipe the kitchen counter with the sponge"
    expect: {"outcome": "planned", "steps": ["grab(sponge)", "wipe(kitchen_counter)"]}
    tags: ["language", "wipe", "single", "roles"]
    note: "instrument"
  - id: "home-kitchen-015"
    say: "Clean the coffee table"
    expect: {"outcome": "planned", "steps": ["wipe(coffee_table)"]}
    tags: ["language", "wipe", "single", "phrasing"]
  - id: "home-kitchen-016"
    say: "Dust the tv stand"
    expect: {"outcome": "planned", "steps": ["wipe(tv_stand)"]}
    tags: ["language", "wipe", "single"]
  - id: "home-kitchen-017"
    say: "Throw away the napkin"
    expect: {"outcome": "planned", "steps": ["grab(napkin)", "throw(napkin, trash_bin)"]}
    tags: ["language", "throw", "single"]
  - id: "home-kitchen-018"
    say: "Toss the banana in the trash can"
    expect: {"outcome": "planned", "steps": ["throw(banana, trash_bin)"]}
    tags: ["language", "throw", "single", "phrasing"]
    note: "\"trash can\" for the bin"
  - id: "home-kitchen-019"
    say: "Stir the coffee with the spoon"
    expect: {"outcome": "planned", "steps": ["stir(coffee, spoon)"]}
    tags: ["language", "stir", "single", "roles"]
  - id: "home-kitchen-020"
    say: "Stir the coffee"
    expect: {"outcome": "planned", "steps": ["stir(coffee, spoon)"]}
    note: "no tool said: the spoon in the cutlery drawer"
    tags: ["language", "stir", "single"]
  - id: "home-kitchen-021"
    say: "Find my keys"
    expect: {"outcome": "planned", "steps": ["find(keys)"]}
    tags: ["language", "find", "single"]
  - id: "home-kitchen-022"
    say: "Look for the TV remote"
    expect: {"outcome": "planned", "steps": ["find(tv_remote)"]}
    tags: ["language", "find", "single", "phrasing"]
  - id: "home-kitchen-023"
    say: "Can you locate my phone?"
    expect: {"outcome": "planned", "steps": ["find(phone)"]}
    tags: ["language", "find", "single", "phrasing"]
  - id: "home-kitchen-024"
    say: "Go to the bedroom"
    expect: {"outcome": "planned", "steps": ["walk_to(bedroom)"]}
    tags: ["language", "goto", "single"]
  - id: "home-kitchen-025"
    say: "Head over to the dining room"
    expect: {"outcome": "planned", "steps": ["walk_to(dining_room)"]}
    tags: ["language", "goto", "single", "phrasing"]
  - id: "home-kitchen-026"
    say: "Go to the sofa"
    expect: {"outcome": "planned", "steps": ["walk_to(sofa)"]}
    tags: ["language", "goto", "single"]
  - id: "home-kitchen-027"
    say: "Wait for two minutes"
    expect: {"outcome": "planned", "steps": ["wait()"]}
    tags: ["language", "wait", "single", "roles"]
  - id: "home-kitchen-028"
    say: "Leave the kitchen and wait in the hallway"
    expect: {"outcome": "planned", "steps": ["walk_to(hallway)", "wait()"]}
    tags: ["language", "leave", "wait", "multi"]
  - id: "home-kitchen-029"
    say: "Please leave the kitchen"
    expect: {"outcome": "planned"}
    tags: ["language", "leave", "single"]
    note: "the robot is in the kitchen; any room outside it will do"
  - id: "home-kitchen-030"
    say: "Water the plant with the water from the fridge"
    expect: {"outcome": "planned", "steps": ["grab(water)", "pour_into(water, plant_pot)"]}
    tags: ["language", "water", "single", "roles"]
  - id: "home-kitchen-031"
    say: "Water the plant"
    expect: {"outcome": "planned"}
    tags: ["language", "water", "single"]
    note: "one plant (plant_pot); the water it is given may come from the water, the vase or a glass, so no step is fixed"
  - id: "home-kitchen-032"
    say: "Empty the vase into the plant pot"
    expect: {"outcome": "planned", "steps": ["grab(vase)", "empty(vase, plant_pot)"]}
    tags: ["language", "empty", "single", "roles"]
  - id: "home-kitchen-033"
    say: "Throw the napkin into the trash bin, please"
    expect: {"outcome": "planned", "steps": ["throw(napkin, trash_bin)"]}
    tags: ["language", "throw", "single", "phrasing"]
  - id: "home-kitchen-034"
    say: "Search for the umbrella"
    expect: {"outcome": "planned", "steps": ["find(umbrella)"]}
    tags: ["language", "find", "single", "phrasing"]
