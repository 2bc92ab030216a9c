# seed:home, asked by person_1. Put / place / store / insert, tidy / put away, drop.
world: seed:home
user: person_1
scenarios:
  - id: "home-put-001"
    say: "Put the mug on the coffee table"
    expect: {"outcome": "planned", "steps": ["grab(mug)", "put_on(mug, coffee_table)"]}
    tags: ["language", "put", "single"]
  - id: "home-put-002"
    say: "Place the novel on the bedside table"
    expect: {"outcome": "planned", "steps": ["grab(novel)", "put_on(novel, bedside_table)"]}
    tags: ["language", "put", "single"]
  - id: "home-put-003"
    say: "Put the banana in the fridge"
    expect: {"outcome": "planned", "steps": ["grab(banana)", "put_in(banana, fridge)"]}
    tags: ["language", "put", "single"]
  - id: "home-put-004"
    say: "Store the bread in the kitchen cabinet"
    expect: {"outcome": "planned", "steps": ["grab(bread_loaf)", "put_in(bread_loaf, kitchen_cabinet)"]}
    tags: ["language", "put", "single", "phrasing"]
  - id: "home-put-005"
    say: "Could you put the keys onto the sideboard"
    expect: {"outcome": "planned", "steps": ["grab(keys)", "put_on(keys, sideboard)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "home-put-006"
    say: "Set the napkin down on the serving tray"
    expect: {"outcome": "planned", "steps": ["grab(napkin)", "put_on(napkin, serving_tray)"]}
    tags: ["language", "put", "single", "phrasing"]
  - id: "home-put-007"
    say: "Insert the spoon into the mug"
    expect: {"outcome": "planned", "steps": ["grab(spoon)", "put_in(spoon, mug)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "home-put-008"
    say: "Put the keys next to the laptop"
    expect: {"outcome": "planned", "steps": ["grab(keys)", "put_on(keys, coffee_table)"]}
    tags: ["language", "put", "single", "roles"]
    note: "the laptop is on the coffee table, so next to it is on the coffee table"
  - id: "home-put-009"
    say: "Put the toy car into the toy box"
    expect: {"outcome": "planned", "steps": ["grab(toy_car)", "put_in(toy_car, toy_box)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "home-put-010"
    say: "Put the toys away"
    expect: {"outcome": "planned", "steps": ["put_in(ball, toy_box)"]}
    tags: ["language", "tidy", "single"]
    note: "every toy goes into the toy box; only one of them is checked"
  - id: "home-put-011"
    say: "Tidy up the building blocks"
    expect: {"outcome": "planned", "steps": ["grab(building_blocks)", "put_in(building_blocks, toy_box)"]}
    tags: ["language", "tidy", "single"]
  - id: "home-put-012"
    say: "Please put the teddy bear in the toy box for me"
    expect: {"outcome": "planned", "steps": ["put_in(teddy_bear, toy_box)"]}
    tags: ["language", "put", "single", "phrasing"]
  - id: "home-put-013"
    say: "Place the pillow on the sofa"
    expect: {"outcome": "planned", "steps": ["grab(pillow)", "put_on(pillow, sofa)"]}
    tags: ["language", "put", "single"]
  - id: "home-put-014"
    say: "Move the umbrella from the hallway to the kitchen counter"
    expect: {"outcome": "planned", "steps": ["grab(umbrella)", "put_on(umbrella, kitchen_counter)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "home-put-015"
    say: "Put the soap on the kitchen counter"
    expect: {"outcome": "planned", "steps": ["grab(soap)", "put_on(soap, kitchen_counter)"]}
    tags: ["language", "put", "single"]
  - id: "home-put-016"
    say: "Put the towel on the bathroom counter"
    expect: {"outcome": "planned", "steps": ["grab(towel)", "put_on(towel, bathroom_counter)"]}
    tags: ["language", "put", "single"]
  - id: "home-put-017"
    say: "Put the apple and the banana on the serving tray"
    expect: {"outcome": "planned", "steps": ["put_on(apple, serving_tray)", "put_on(banana, serving_tray)"]}
    tags: ["language", "put", "multi"]
    note: "a list of objects"
  - id: "home-put-018"
    say: "Put the glass in the fridge"
    expect: {"outcome": "planned", "steps": ["grab(glass_cup)", "put_in(glass_cup, fridge)"]}
    tags: ["language", "put", "single"]
  - id: "home-put-019"
    say: "Put the knife away in the drawer"
    expect: {"outcome": "planned", "steps": ["grab(knife)", "put_in(knife, cutlery_drawer)"]}
    tags: ["language", "tidy", "single", "roles"]
  - id: "home-put-020"
    say: "Pick up the ball and drop it"
    expect: {"outcome": "planned", "steps": ["grab(ball)", "drop(ball)"]}
    tags: ["language", "drop", "multi", "coreference"]
  - id: "home-put-021"
    say: "Put the plate in the microwave"
    expect: {"outcome": "planned", "steps": ["grab(plate)", "put_in(plate, microwave)"]}
    tags: ["language", "put", "single"]
    note: "only put in, not switched on"
  - id: "home-put-022"
    say: "Place the phone on the tv stand"
    expect: {"outcome": "planned", "steps": ["grab(phone)", "put_on(phone, tv_stand)"]}
    tags: ["language", "put", "single"]
  - id: "home-put-023"
    say: "Tidy up the living room"
    expect: {"outcome": "planned", "steps": ["put_in(toy_car, toy_box)"]}
    tags: ["language", "tidy", "single"]
    note: "the things loose on the living-room floor are toys and they belong in the toy box; only one is checked"
  - id: "home-put-024"
    say: "put the dish soap on the kitchen shelf"
    expect: {"outcome": "planned", "steps": ["grab(dish_soap)", "put_on(dish_soap, kitchen_shelf)"]}
    tags: ["language", "put", "single", "phrasing"]
  - id: "home-put-025"
    say: "Grab the teddy bear and let go of it on the sofa"
    expect: {"outcome": "planned", "steps": ["grab(teddy_bear)"]}
    tags: ["language", "drop", "multi", "phrasing"]
    note: "letting go over the sofa may be a drop or a put_on; only the grab is checked"
