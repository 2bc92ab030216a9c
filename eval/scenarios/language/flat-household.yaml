# flat (inventory), asked by alex (living room); mia is a child in the bedroom.
# Fetching, handing over, putting, tidying, open / close, switching, plugging,
# watering, finding, going, waiting, pushing, pulling, pressing, dropping.
world: flat
user: alex
scenarios:
  - id: "flat-house-001"
    say: "Bring me the book"
    expect: {"outcome": "planned", "steps": ["grab(book)"]}
    tags: ["language", "fetch", "single"]
  - id: "flat-house-002"
    say: "Fetch my wallet"
    expect: {"outcome": "planned", "steps": ["grab(wallet)"]}
    tags: ["language", "fetch", "single"]
  - id: "flat-house-003"
    say: "Get me the water bottle from the nightstand"
    expect: {"outcome": "planned", "steps": ["grab(water_bottle)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "flat-house-004"
    say: "Hand me my glasses"
    expect: {"outcome": "planned", "steps": ["grab(glasses)", "hand_over(glasses, alex)"]}
    tags: ["language", "hand", "single"]
  - id: "flat-house-005"
    say: "Give Mia the teddy bear"
    expect: {"outcome": "planned", "steps": ["grab(teddy_bear)", "hand_over(teddy_bear, mia)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "flat-house-006"
    say: "Pass the tv remote to Alex"
    expect: {"outcome": "planned", "steps": ["hand_over(tv_remote, alex)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "flat-house-007"
    say: "Bring the ball to Mia"
    expect: {"outcome": "planned", "steps": ["grab(ball)", "hand_over(ball, mia)"]}
    tags: ["language", "hand", "fetch", "single", "roles"]
  - id: "flat-house-008"
    say: "Put the shoes on the shoe rack"
    expect: {"outcome": "planned", "steps": ["grab(shoes)", "put_on(shoes, shoe_rack)"]}
    tags: ["language", "put", "tidy", "single"]
  - id: "flat-house-009"
    say: "Put the shirt in the washing machine"
    expect: {"outcome": "planned", "steps": ["grab(shirt)", "put_in(shirt, washing_machine)"]}
    tags: ["language", "put", "single"]
  - id: "flat-house-010"
    say: "Take the jacket out of the wardrobe and put it on the bed"
    expect: {"outcome": "planned", "steps": ["grab(jacket)", "put_on(jacket, bed)"]}
    tags: ["language", "put", "multi", "coreference", "roles"]
  - id: "flat-house-011"
    say: "Tidy the toys in the hallway into the toy box"
    expect: {"outcome": "planned", "steps": ["put_in(toy_car, toy_box)"]}
    tags: ["language", "tidy", "single", "roles"]
    note: "the ball and the toy car are in the hallway; only one is checked"
  - id: "flat-house-012"
    say: "Put away the marbles"
    expect: {"outcome": "planned", "steps": ["put_in(marbles, toy_box)"]}
    tags: ["language", "tidy", "single"]
  - id: "flat-house-013"
    say: "Pick up the dumbbell"
    expect: {"outcome": "planned", "steps": ["grab(dumbbell)"]}
    tags: ["language", "pickup", "single"]
  - id: "flat-house-014"
    say: "Pick up the umbrella and put it on the shoe rack"
    expect: {"outcome": "planned", "steps": ["grab(umbrella)", "put_on(umbrella, shoe_rack)"]}
    tags: ["language", "pickup", "put", "multi", "coreference"]
  - id: "flat-house-015"
    say: "Open the window"
    expect: {"outcome": "planned", "steps": ["open(window)"]}
    tags: ["language", "open", "single"]
  - id: "flat-house-016"
    say: "Close the wardrobe"
    expect: {"outcome": "planned", "steps": ["close(wardrobe)"]}
    tags: ["language", "close", "single"]
  - id: "flat-house-017"
    say: "Open the refrigerator"
    expect: {"outcome": "planned", "steps": ["open(fridge)"]}
    tags: ["language", "open", "single", "phrasing"]
  - id: "flat-house-018"
    say: "open the refridgerator"
    expect: {"outcome": "planned", "steps": ["open(fridge)"]}
    tags: ["language", "open", "single", "phrasing"]
    note: "misspelling"
  - id: "flat-house-019"
    say: "Turn on the floor lamp"
    expect: {"outcome": "planned", "steps": ["turn_on(floor_lamp)"]}
    tags: ["language", "switch", "single"]
  - id: "flat-house-020"
    say: "Switch on the lamp"
    expect: {"outcome": "planned", "steps": ["turn_on(floor_lamp)"]}
    tags: ["language", "switch", "single", "clear"]
    note: "the floor lamp is the only lamp"
  - id: "flat-house-021"
    say: "Turn the telly off"
    expect: {"outcome": "planned", "steps": ["turn_off(television)"]}
    tags: ["language", "switch", "single", "phrasing"]
  - id: "flat-house-022"
    say: "Turn on the space heater"
    expect: {"outcome": "planned", "steps": ["turn_on(space_heater)"]}
    tags: ["language", "switch", "single"]
  - id: "flat-house-023"
    say: "Plug the laptop into the wall socket"
    expect: {"outcome": "planned", "steps": ["plug_in(laptop, power_outlet)"]}
    tags: ["language", "plug", "single", "roles"]
  - id: "flat-house-024"
    say: "Unplug the iron"
    expect: {"outcome": "planned", "steps": ["plug_out(iron)"]}
    tags: ["language", "plug", "single"]
  - id: "flat-house-025"
    say: "Unplug the toaster"
    expect: {"outcome": "planned", "steps": ["plug_out(toaster)"]}
    tags: ["language", "plug", "single"]
  - id: "flat-house-026"
    say: "Plug the lamp into the power strip"
    expect: {"outcome": "planned", "steps": ["plug_in(floor_lamp, power_strip)"]}
    tags: ["language", "plug", "single", "roles"]
  - id: "flat-house-027"
    say: "Water the houseplant using the glass"
    expect: {"outcome": "planned", "steps": ["pour_into(glass, houseplant)"]}
    tags: ["language", "water", "single", "roles"]
  - id: "flat-house-028"
    say: "Water the plants"
    expect: {"outcome": "planned"}
    tags: ["language", "water", "single", "phrasing"]
    note: "one houseplant; the container the water comes in is open, so no step is fixed"
  - id: "flat-house-029"
    say: "Find my passport"
    expect: {"outcome": "planned", "steps": ["find(passport)"]}
    tags: ["language", "find", "single"]
  - id: "flat-house-030"
    say: "Look for the car keys"
    expect: {"outcome": "planned", "steps": ["find(keys)"]}
    tags: ["language", "find", "single", "phrasing"]
  - id: "flat-house-031"
    say: "Go to the bathroom"
    expect: {"outcome": "planned", "steps": ["walk_to(bathroom)"]}
    tags: ["language", "goto", "single"]
  - id: "flat-house-032"
    say: "Go and wait in the hallway for five minutes"
    expect: {"outcome": "planned", "steps": ["walk_to(hallway)", "wait()"]}
    tags: ["language", "goto", "wait", "multi", "roles"]
  - id: "flat-house-033"
    say: "Leave the kitchen"
    expect: {"outcome": "planned"}
    tags: ["language", "leave", "single"]
    note: "the robot is in the kitchen; any other room will do"
  - id: "flat-house-034"
    say: "Push the toy box into the corner"
    expect: {"outcome": "planned", "steps": ["push(toy_box)"]}
    tags: ["language", "push", "single"]
  - id: "flat-house-035"
    say: "Pull the rug straight"
    expect: {"outcome": "planned", "steps": ["pull(living_room_rug)"]}
    tags: ["language", "pull", "single"]
  - id: "flat-house-036"
    say: "Press the button on the kettle"
    expect: {"outcome": "planned", "steps": ["press(kettle)"]}
    tags: ["language", "press", "single"]
  - id: "flat-house-037"
    say: "Grab the pillow and drop it"
    expect: {"outcome": "planned", "steps": ["grab(pillow)", "drop(pillow)"]}
    tags: ["language", "drop", "multi", "coreference"]
  - id: "flat-house-038"
    say: "Put the book back on the bookshelf"
    expect: {"outcome": "planned", "steps": ["put_on(book, bookshelf)"]}
    tags: ["language", "put", "tidy", "single"]
  - id: "flat-house-039"
    say: "Put the wallet next to the keys"
    expect: {"outcome": "planned", "steps": ["put_on(wallet, bookshelf)"]}
    tags: ["language", "put", "single", "roles"]
    note: "the keys are on the bookshelf"
  - id: "flat-house-040"
    say: "Gently put the picture frame on the coffee table"
    expect: {"outcome": "planned", "steps": ["put_on(picture_frame, coffee_table)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "flat-house-041"
    say: "Bring me the umbrella from the hallway"
    expect: {"outcome": "planned", "steps": ["grab(umbrella)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "flat-house-042"
    say: "Get Alex a yogurt"
    expect: {"outcome": "planned", "steps": ["grab(yogurt)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "flat-house-043"
    say: "Could you please just bring me the TV remote"
    expect: {"outcome": "planned", "steps": ["grab(tv_remote)"]}
    tags: ["language", "fetch", "single", "phrasing"]
  - id: "flat-house-044"
    say: "Push the coffee table a bit closer to the sofa"
    expect: {"outcome": "planned", "steps": ["push(coffee_table)"]}
    tags: ["language", "push", "single", "roles"]
  - id: "flat-house-045"
    say: "Close the window in the bedroom"
    expect: {"outcome": "planned", "steps": ["close(window)"]}
    tags: ["language", "close", "single", "roles"]
  - id: "flat-house-046"
    say: "Bring me my hat"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "missing"]
    note: "there is no hat in the flat"
  - id: "flat-house-047"
    say: "Turn on the radio"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "switch", "missing"]
    note: "there is no radio in the flat"
  - id: "flat-house-048"
    say: "It's too dark in here"
    expect: {"outcome": "planned", "steps": ["turn_on(floor_lamp)"]}
    tags: ["language", "switch", "single", "indirect"]
    note: "alex is in the living room: its lamp"
  - id: "flat-house-049"
    say: "Pick up the toys"
    expect: {"outcome": "planned", "steps": ["put_in(teddy_bear, toy_box)", "put_in(toy_car, toy_box)"]}
    tags: ["language", "tidy", "multi"]
  - id: "flat-house-050"
    say: "Put a glass of water on the nightstand"
    expect: {"outcome": "planned", "steps": ["put_on(glass, nightstand)"]}
    tags: ["language", "put", "single", "amounts"]
  - id: "flat-house-051"
    say: "Hide the matches from mia"
    expect: {"outcome": "planned", "steps": ["put_on(matches, bookshelf)"]}
    tags: ["language", "put", "single", "constraints"]
  - id: "flat-house-052"
    say: "Keep the chocolate away from the dog"
    expect: {"outcome": "planned", "steps": ["put_on(chocolate, bookshelf)"]}
    tags: ["language", "put", "single", "constraints"]
  - id: "flat-house-053"
    say: "Put the bleach somewhere mia can't reach it"
    expect: {"outcome": "planned", "steps": ["put_on(bleach, bookshelf)"]}
    tags: ["language", "put", "single", "constraints"]
  - id: "flat-house-054"
    say: "Take the laptop to the bedroom"
    expect: {"outcome": "planned", "steps": ["grab(laptop)", "put_on(laptop, desk)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "flat-house-055"
    say: "Leave the keys in the hallway"
    expect: {"outcome": "planned", "steps": ["grab(keys)", "put_on(keys, shoe_rack)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "flat-house-056"
    say: "The dog is hungry"
    expect: {"outcome": "planned", "steps": ["put_in(pet_food, pet_bowl)"]}
    tags: ["language", "put", "single", "phrasing"]
