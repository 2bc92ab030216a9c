# flat (inventory), asked by alex. Several steps, references back, constraints.
world: flat
user: alex
scenarios:
  - id: "flat-multi-001"
    say: "Take the milk out of the fridge, pour some into the mug, and put it back"
    expect: {"outcome": "planned", "steps": ["grab(milk)", "pour_into(milk, mug)", "put_in(milk, fridge)"]}
    tags: ["language", "fetch", "pour", "put", "multi", "coreference"]
  - id: "flat-multi-002"
    say: "Fill the kettle at the tap, switch it on, and when it boils pour the water into the mug"
    expect: {"outcome": "planned", "steps": ["fill(kettle, faucet)", "turn_on(kettle)", "pour_into(kettle, mug)"]}
    tags: ["language", "fill", "heat", "pour", "multi", "coreference"]
  - id: "flat-multi-003"
    say: "Toast the bread and then spread the cheese on it"
    expect: {"outcome": "planned", "steps": ["put_in(bread, toaster)", "turn_on(toaster)", "spread(cheese, bread)"]}
    tags: ["language", "heat", "spread", "multi", "coreference"]
  - id: "flat-multi-004"
    say: "Wash the plate and put it in the cabinet"
    expect: {"outcome": "planned", "steps": ["wash(plate)", "put_in(plate, kitchen_cabinet)"]}
    tags: ["language", "wash", "put", "multi", "coreference"]
  - id: "flat-multi-005"
    say: "Light the candle, wait two minutes, then blow it out"
    expect: {"outcome": "planned", "steps": ["light(candle)", "wait()", "extinguish(candle)"]}
    tags: ["language", "light", "wait", "multi", "coreference", "roles"]
  - id: "flat-multi-006"
    say: "Turn off the television and the floor lamp"
    expect: {"outcome": "planned", "steps": ["turn_off(television)", "turn_off(floor_lamp)"]}
    tags: ["language", "switch", "multi"]
  - id: "flat-multi-007"
    say: "Bring me the book, the glasses and the tea"
    expect: {"outcome": "planned", "steps": ["grab(book)", "grab(glasses)", "grab(tea)"]}
    tags: ["language", "fetch", "multi"]
  - id: "flat-multi-008"
    say: "First put the shirt in the washing machine, then close it, and finally switch it on"
    expect: {"outcome": "planned", "steps": ["put_in(shirt, washing_machine)", "close(washing_machine)", "turn_on(washing_machine)"]}
    tags: ["language", "put", "close", "switch", "multi", "coreference"]
  - id: "flat-multi-009"
    say: "After you slice the cheese, put it on the plate"
    expect: {"outcome": "planned", "steps": ["cut(cheese)", "put_on(cheese, plate)"]}
    tags: ["language", "cut", "put", "multi", "coreference"]
  - id: "flat-multi-010"
    say: "Close the window before you turn on the space heater"
    expect: {"outcome": "planned", "steps": ["close(window)", "turn_on(space_heater)"]}
    tags: ["language", "close", "switch", "multi"]
  - id: "flat-multi-011"
    say: "Unplug the iron before you put it in the wardrobe"
    expect: {"outcome": "planned", "steps": ["plug_out(iron)", "put_in(iron, wardrobe)"]}
    tags: ["language", "plug", "put", "multi", "coreference"]
  - id: "flat-multi-012"
    say: "Take the apple and the banana from the kitchen table to Alex"
    expect: {"outcome": "planned", "steps": ["grab(apple)", "grab(banana)"]}
    tags: ["language", "fetch", "multi", "roles"]
  - id: "flat-multi-013"
    say: "Pick up the ball and the toy car from the hallway and put them in the toy box"
    expect: {"outcome": "planned", "steps": ["put_in(ball, toy_box)", "put_in(toy_car, toy_box)"]}
    tags: ["language", "tidy", "multi", "coreference", "roles"]
  - id: "flat-multi-014"
    say: "Get the glass from the cabinet, fill it at the tap, and give it to Mia"
    expect: {"outcome": "planned", "steps": ["grab(glass)", "fill(glass, faucet)", "hand_over(glass, mia)"]}
    tags: ["language", "fetch", "fill", "hand", "multi", "coreference"]
  - id: "flat-multi-015"
    say: "Go to the bedroom and close the window there"
    expect: {"outcome": "planned", "steps": ["close(window)"]}
    tags: ["language", "goto", "close", "multi", "coreference"]
  - id: "flat-multi-016"
    say: "Wash the wine glass and put the same one on the counter"
    expect: {"outcome": "planned", "steps": ["wash(wine_glass)", "put_on(wine_glass, counter)"]}
    tags: ["language", "wash", "put", "multi", "coreference"]
  - id: "flat-multi-017"
    say: "Turn off the laptop before pouring the tea into the mug"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop)", "pour_into(tea, mug)"]}
    tags: ["language", "switch", "pour", "multi", "constraints"]
  - id: "flat-multi-018"
    say: "Heat the milk in the microwave, but don't touch the stove"
    expect: {"outcome": "planned", "steps": ["grab(milk)", "turn_on(microwave)"]}
    tags: ["language", "heat", "constraints"]
    note: "corrected - the milk is in a cardboard carton, so it is poured into something first (which container is open) and that is heated; the carton itself does not go in"
  - id: "flat-multi-019"
    say: "Clean the kitchen table without using the bleach"
    expect: {"outcome": "planned", "steps": ["wipe(kitchen_table)"]}
    tags: ["language", "wipe", "constraints"]
  - id: "flat-multi-020"
    say: "Make toast, but don't leave the toaster on"
    expect: {"outcome": "planned", "steps": ["put_in(bread, toaster)", "turn_on(toaster)", "turn_off(toaster)"]}
    tags: ["language", "heat", "switch", "constraints"]
  - id: "flat-multi-021"
    say: "Light the fireplace and then close the window"
    expect: {"outcome": "planned", "steps": ["light(fireplace)", "close(window)"]}
    tags: ["language", "light", "close", "multi"]
  - id: "flat-multi-022"
    say: "Wipe the coffee table, then put the tea back on it"
    expect: {"outcome": "planned", "steps": ["wipe(coffee_table)", "put_on(tea, coffee_table)"]}
    tags: ["language", "wipe", "put", "multi", "coreference"]
  - id: "flat-multi-023"
    say: "Open the fridge, take out the cheese and the yogurt, and close the fridge"
    expect: {"outcome": "planned", "steps": ["open(fridge)", "grab(cheese)", "grab(yogurt)", "close(fridge)"]}
    tags: ["language", "open", "fetch", "close", "multi"]
  - id: "flat-multi-024"
    say: "Put the knife in the dishwasher and then switch it on"
    expect: {"outcome": "planned", "steps": ["put_in(knife, dishwasher)", "turn_on(dishwasher)"]}
    tags: ["language", "put", "switch", "multi", "coreference"]
  - id: "flat-multi-025"
    say: "Rinse the grapes, put them in the fruit bowl and bring the bowl to me"
    expect: {"outcome": "planned", "steps": ["wash(grapes)", "put_in(grapes, fruit_bowl)", "grab(fruit_bowl)"]}
    tags: ["language", "wash", "put", "fetch", "multi", "coreference"]
  - id: "flat-multi-026"
    say: "Blow out the candle before you leave the kitchen"
    expect: {"outcome": "planned", "steps": ["extinguish(candle)"]}
    tags: ["language", "light", "leave", "constraints"]
  - id: "flat-multi-027"
    say: "Crack the egg into the frying pan, then turn on the stove, and turn it off after five minutes"
    expect: {"outcome": "planned", "steps": ["break(egg, frying_pan)", "turn_on(stove)", "wait()", "turn_off(stove)"]}
    tags: ["language", "break", "switch", "wait", "multi", "coreference", "roles"]
  - id: "flat-multi-028"
    say: "Put the keys and the wallet in the handbag"
    expect: {"outcome": "planned", "steps": ["put_in(keys, handbag)", "put_in(wallet, handbag)"]}
    tags: ["language", "put", "multi"]
  - id: "flat-multi-029"
    say: "Take the glasses off the nightstand and put them on the desk, next to the pen"
    expect: {"outcome": "planned", "steps": ["grab(glasses)", "put_on(glasses, desk)"]}
    tags: ["language", "put", "multi", "coreference", "roles"]
  - id: "flat-multi-030"
    say: "Fetch my glasses from the nightstand and my phone from the coffee table"
    expect: {"outcome": "planned", "steps": ["grab(glasses)", "grab(phone)"]}
    tags: ["language", "fetch", "multi", "roles"]
  - id: "flat-multi-031"
    say: "Bring me the phone, then the keys"
    expect: {"outcome": "planned", "steps": ["grab(phone)", "grab(keys)"]}
    tags: ["language", "fetch", "multi", "coreference"]
  - id: "flat-multi-032"
    say: "Grab the napkin from the kitchen table and the banana"
    expect: {"outcome": "planned", "steps": ["grab(napkin)", "grab(banana)"]}
    tags: ["language", "pick_up", "multi", "roles"]
