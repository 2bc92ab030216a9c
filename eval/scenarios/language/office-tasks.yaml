# office (inventory), asked by sam (an employee, in the open office). The desk holds
# laptop, monitor, keyboard, stapler, scissors, coffee, document_file, passport,
# phone, staples, paper and a book; the bookshelf book_2, glue, box_cutter, trophy;
# the kitchenette counter kettle, coffee_machine, mug, toaster, water, paper_cup.
world: office
user: sam
scenarios:
  - id: "office-task-001"
    say: "Bring me the coffee"
    expect: {"outcome": "planned", "steps": ["grab(coffee)"]}
    tags: ["language", "fetch", "single"]
  - id: "office-task-002"
    say: "Hand me the stapler"
    expect: {"outcome": "planned", "steps": ["grab(stapler)", "hand_over(stapler, sam)"]}
    tags: ["language", "hand", "single"]
  - id: "office-task-003"
    say: "Pass me the scissors, handle first"
    expect: {"outcome": "planned", "steps": ["hand_over(scissors, sam)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "office-task-004"
    say: "Get me the sandwich from the fridge"
    expect: {"outcome": "planned", "steps": ["open(fridge)", "grab(sandwich)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "office-task-005"
    say: "Fetch the glue from the bookshelf"
    expect: {"outcome": "planned", "steps": ["grab(glue)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "office-task-006"
    say: "Put the document file on the bookshelf"
    expect: {"outcome": "planned", "steps": ["grab(document_file)", "put_on(document_file, bookshelf)"]}
    tags: ["language", "put", "single"]
  - id: "office-task-007"
    say: "Put the trophy on the desk"
    expect: {"outcome": "planned", "steps": ["grab(trophy)", "put_on(trophy, desk)"]}
    tags: ["language", "put", "single"]
  - id: "office-task-008"
    say: "Place the mug in the sink"
    expect: {"outcome": "planned", "steps": ["put_in(mug, sink)"]}
    tags: ["language", "put", "single"]
  - id: "office-task-009"
    say: "Put the yogurt on the counter"
    expect: {"outcome": "planned", "steps": ["grab(yogurt)", "put_on(yogurt, counter)"]}
    tags: ["language", "put", "single"]
  - id: "office-task-010"
    say: "Heat the sandwich in the microwave"
    expect: {"outcome": "planned", "steps": ["put_in(sandwich, microwave)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "roles"]
  - id: "office-task-011"
    say: "Microwave the coffee for one minute"
    expect: {"outcome": "planned", "steps": ["put_in(coffee, microwave)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "roles"]
  - id: "office-task-012"
    say: "Boil the kettle"
    expect: {"outcome": "planned", "steps": ["turn_on(kettle)"]}
    tags: ["language", "heat", "switch", "single"]
  - id: "office-task-013"
    say: "Fill the paper cup at the water dispenser"
    expect: {"outcome": "planned", "steps": ["fill(paper_cup, water_dispenser)"]}
    tags: ["language", "fill", "single", "roles"]
  - id: "office-task-014"
    say: "Fill the kettle at the tap and switch it on"
    expect: {"outcome": "planned", "steps": ["fill(kettle, faucet)", "turn_on(kettle)"]}
    tags: ["language", "fill", "switch", "multi", "coreference"]
  - id: "office-task-015"
    say: "Pour the milk into the mug"
    expect: {"outcome": "planned", "steps": ["pour_into(milk, mug)"]}
    tags: ["language", "pour", "single"]
  - id: "office-task-016"
    say: "Pour the water into the mug"
    expect: {"outcome": "planned", "steps": ["pour_into(water, mug)"]}
    tags: ["language", "pour", "single"]
  - id: "office-task-017"
    say: "Wash the mug with dish soap"
    expect: {"outcome": "planned", "steps": ["wash(mug)"]}
    tags: ["language", "wash", "single", "roles"]
  - id: "office-task-018"
    say: "Wipe the whiteboard"
    expect: {"outcome": "planned", "steps": ["wipe(whiteboard)"]}
    tags: ["language", "wipe", "single"]
  - id: "office-task-019"
    say: "Dust the bookshelf"
    expect: {"outcome": "planned", "steps": ["wipe(bookshelf)"]}
    tags: ["language", "wipe", "single"]
  - id: "office-task-020"
    say: "Clean the desk"
    expect: {"outcome": "planned", "steps": ["wipe(desk)"]}
    tags: ["language", "wipe", "single"]
  - id: "office-task-021"
    say: "Throw the paper in the recycling bin"
    expect: {"outcome": "planned", "steps": ["throw(paper, recycling_bin)"]}
    tags: ["language", "throw", "single", "roles"]
  - id: "office-task-022"
    say: "Chuck the staples in the office bin"
    expect: {"outcome": "planned", "steps": ["throw(staples, office_bin)"]}
    tags: ["language", "throw", "single", "phrasing"]
  - id: "office-task-023"
    say: "Put the paper in the paper shredder"
    expect: {"outcome": "planned", "steps": ["put_in(paper, paper_shredder)"]}
    tags: ["language", "put", "single"]
  - id: "office-task-024"
    say: "Turn on the desk lamp"
    expect: {"outcome": "planned", "steps": ["turn_on(desk_lamp)"]}
    tags: ["language", "switch", "single"]
  - id: "office-task-025"
    say: "Switch off the monitor"
    expect: {"outcome": "planned", "steps": ["turn_off(monitor)"]}
    tags: ["language", "switch", "single"]
  - id: "office-task-026"
    say: "Turn on the printer"
    expect: {"outcome": "planned", "steps": ["turn_on(printer)"]}
    tags: ["language", "switch", "single"]
  - id: "office-task-027"
    say: "Power down the laptop"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop)"]}
    tags: ["language", "switch", "single", "phrasing"]
  - id: "office-task-028"
    say: "Open the laptop"
    expect: {"outcome": "planned", "steps": ["open(laptop)"]}
    tags: ["language", "open", "single"]
  - id: "office-task-029"
    say: "Close the fridge"
    expect: {"outcome": "planned", "steps": ["close(fridge)"]}
    tags: ["language", "close", "single"]
  - id: "office-task-030"
    say: "Plug the laptop into the power strip"
    expect: {"outcome": "planned", "steps": ["plug_in(laptop, power_strip)"]}
    tags: ["language", "plug", "single", "roles"]
  - id: "office-task-031"
    say: "Unplug the space heater"
    expect: {"outcome": "planned", "steps": ["plug_out(space_heater)"]}
    tags: ["language", "plug", "single"]
  - id: "office-task-032"
    say: "Plug the desk lamp into the outlet"
    expect: {"outcome": "planned", "steps": ["plug_in(desk_lamp, power_outlet)"]}
    tags: ["language", "plug", "single", "roles"]
  - id: "office-task-033"
    say: "Water the houseplant with the water from the counter"
    expect: {"outcome": "planned", "steps": ["grab(water)", "pour_into(water, houseplant)"]}
    tags: ["language", "water", "single", "roles"]
  - id: "office-task-034"
    say: "Water the plant"
    expect: {"outcome": "planned"}
    tags: ["language", "water", "single"]
    note: "one houseplant; the water may come from the water, the dispenser or the tap, so no step is fixed"
  - id: "office-task-035"
    say: "Find my passport"
    expect: {"outcome": "planned", "steps": ["find(passport)"]}
    tags: ["language", "find", "single"]
  - id: "office-task-036"
    say: "Go to the kitchenette"
    expect: {"outcome": "planned", "steps": ["walk_to(kitchenette)"]}
    tags: ["language", "goto", "single"]
  - id: "office-task-037"
    say: "Wait here for 30 seconds"
    expect: {"outcome": "planned", "steps": ["wait()"]}
    tags: ["language", "wait", "single", "roles"]
  - id: "office-task-038"
    say: "Leave the open office and wait in the kitchenette"
    expect: {"outcome": "planned", "steps": ["walk_to(kitchenette)", "wait()"]}
    tags: ["language", "leave", "wait", "multi"]
  - id: "office-task-039"
    say: "Push the office chair under the desk"
    expect: {"outcome": "planned", "steps": ["push(office_chair)"]}
    tags: ["language", "push", "single", "roles"]
  - id: "office-task-040"
    say: "Pull the office chair out"
    expect: {"outcome": "planned", "steps": ["pull(office_chair)"]}
    tags: ["language", "pull", "single"]
  - id: "office-task-041"
    say: "Press the button on the coffee machine"
    expect: {"outcome": "planned", "steps": ["press(coffee_machine)"]}
    tags: ["language", "press", "single"]
  - id: "office-task-042"
    say: "Stir the coffee"
    expect: {"outcome": "planned", "steps": ["stir(coffee)"]}
    tags: ["language", "stir", "single"]
  - id: "office-task-043"
    say: "Cut the sandwich in half"
    expect: {"outcome": "planned", "steps": ["cut(sandwich)"]}
    tags: ["language", "cut", "single"]
  - id: "office-task-044"
    say: "Cut the paper with the scissors"
    expect: {"outcome": "planned", "steps": ["grab(scissors)", "cut(paper)"]}
    tags: ["language", "cut", "single", "roles"]
  - id: "office-task-045"
    say: "Pick up the staples"
    expect: {"outcome": "planned", "steps": ["grab(staples)"]}
    tags: ["language", "pickup", "single"]
  - id: "office-task-046"
    say: "Take the mug, wash it, fill it at the water dispenser and bring it to me"
    expect: {"outcome": "planned", "steps": ["grab(mug)", "wash(mug)", "fill(mug, water_dispenser)"]}
    tags: ["language", "wash", "fill", "fetch", "multi", "coreference"]
  - id: "office-task-047"
    say: "Turn off the laptop and the monitor, then switch off the desk lamp"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop)", "turn_off(monitor)", "turn_off(desk_lamp)"]}
    tags: ["language", "switch", "multi"]
  - id: "office-task-048"
    say: "Heat the sandwich, then put it on the desk"
    expect: {"outcome": "planned", "steps": ["put_in(sandwich, microwave)", "turn_on(microwave)", "put_on(sandwich, desk)"]}
    tags: ["language", "heat", "put", "multi", "coreference"]
  - id: "office-task-049"
    say: "Put the stapler and the scissors on the bookshelf"
    expect: {"outcome": "planned", "steps": ["put_on(stapler, bookshelf)", "put_on(scissors, bookshelf)"]}
    tags: ["language", "put", "multi"]
  - id: "office-task-050"
    say: "Turn off the laptop before pouring water on the houseplant"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop)", "pour_into(water, houseplant)"]}
    tags: ["language", "switch", "water", "multi", "constraints"]
  - id: "office-task-051"
    say: "Get the yogurt out of the fridge and then close it"
    expect: {"outcome": "planned", "steps": ["grab(yogurt)", "close(fridge)"]}
    tags: ["language", "fetch", "close", "multi", "coreference"]
  - id: "office-task-052"
    say: "Put the book from the bookshelf on the desk and put the trophy there as well"
    expect: {"outcome": "planned", "steps": ["put_on(book, desk)", "put_on(trophy, desk)"]}
    tags: ["language", "put", "multi", "coreference"]
  - id: "office-task-053"
    say: "Bring me the stapler, but don't touch the passport"
    expect: {"outcome": "planned", "steps": ["grab(stapler)"]}
    tags: ["language", "fetch", "constraints"]
  - id: "office-task-054"
    say: "Boil the kettle, wait a couple of minutes, then turn it off"
    expect: {"outcome": "planned", "steps": ["turn_on(kettle)", "wait()", "turn_off(kettle)"]}
    tags: ["language", "heat", "switch", "wait", "multi", "coreference"]
  - id: "office-task-055"
    say: "Put the glue back on the bookshelf after you hand me the scissors"
    expect: {"outcome": "planned", "steps": ["hand_over(scissors, sam)", "put_on(glue, bookshelf)"]}
    tags: ["language", "hand", "put", "multi"]
    note: "\"after\" reverses the said order"
  - id: "office-task-056"
    say: "Please just grab me a yoghurt"
    expect: {"outcome": "planned", "steps": ["grab(yogurt)"]}
    tags: ["language", "fetch", "single", "phrasing"]
    note: "British spelling"
  - id: "office-task-057"
    say: "Grab the paper and let go of it"
    expect: {"outcome": "planned", "steps": ["grab(paper)", "drop(paper)"]}
    tags: ["language", "drop", "multi", "coreference", "phrasing"]
  - id: "office-task-058"
    say: "Spread the yogurt on the sandwich"
    expect: {"outcome": "planned", "steps": ["spread(yogurt, sandwich)"]}
    tags: ["language", "spread", "single", "roles"]
  - id: "office-task-059"
    say: "Press the printer's power button"
    expect: {"outcome": "planned", "steps": ["press(printer)"]}
    tags: ["language", "press", "single", "phrasing"]
  - id: "office-task-060"
    say: "Get me a glass of water from the water dispenser"
    expect: {"outcome": "planned", "steps": ["fill(mug, water_dispenser)"]}
    tags: ["language", "fetch", "single", "roles", "amounts"]
