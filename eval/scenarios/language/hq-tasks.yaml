# seed:office, asked by employee_1 (in the open office). Numbered names: "desk 3" is
# desk_3, "mug 2" is mug_2, "laptop 2" is laptop_2, "employee 3" is employee_3.
# The manager is in the manager's office, the receptionist and a visitor at reception.
world: seed:office
user: employee_1
scenarios:
  - id: "hq-task-001"
    say: "Bring me a coffee"
    expect: {"outcome": "planned", "steps": ["grab(coffee)"]}
    tags: ["language", "fetch", "single", "clear"]
    note: "one coffee (on the coffee machine)"
  - id: "hq-task-002"
    say: "Hand me the stapler"
    expect: {"outcome": "planned", "steps": ["grab(stapler)", "hand_over(stapler, employee_1)"]}
    tags: ["language", "hand", "single"]
  - id: "hq-task-003"
    say: "Bring me the headphones from desk 3"
    expect: {"outcome": "planned", "steps": ["grab(headphones)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "hq-task-004"
    say: "Give the budget report to the manager"
    expect: {"outcome": "planned", "steps": ["grab(budget_report)", "hand_over(budget_report, manager)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hq-task-005"
    say: "Take the printout to the manager"
    expect: {"outcome": "planned", "steps": ["grab(printout)", "hand_over(printout, manager)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hq-task-006"
    say: "Bring the meeting notes to employee 3"
    expect: {"outcome": "planned", "steps": ["grab(meeting_notes)", "hand_over(meeting_notes, employee_3)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hq-task-007"
    say: "Give the visitor a badge"
    expect: {"outcome": "planned", "steps": ["hand_over(visitor_badges, visitor_1)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hq-task-008"
    say: "Pass the visitor log to the receptionist"
    expect: {"outcome": "planned", "steps": ["hand_over(visitor_log, receptionist)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hq-task-009"
    say: "Put the printout on desk 1"
    expect: {"outcome": "planned", "steps": ["grab(printout)", "put_on(printout, desk_1)"]}
    tags: ["language", "put", "single"]
  - id: "hq-task-010"
    say: "Place the binders on the meeting table"
    expect: {"outcome": "planned", "steps": ["grab(binders)", "put_on(binders, meeting_table)"]}
    tags: ["language", "put", "single", "phrasing"]
  - id: "hq-task-011"
    say: "File the contract documents in the filing cabinet"
    expect: {"outcome": "planned", "steps": ["grab(contract_documents)", "put_in(contract_documents, filing_cabinet)"]}
    tags: ["language", "put", "tidy", "single", "phrasing"]
  - id: "hq-task-012"
    say: "Put the cookie jar on the kitchenette shelf"
    expect: {"outcome": "planned", "steps": ["put_on(cookie_jar, kitchenette_shelf)"]}
    tags: ["language", "put", "single"]
  - id: "hq-task-013"
    say: "Put the teaspoon in mug 1"
    expect: {"outcome": "planned", "steps": ["grab(teaspoon)", "put_in(teaspoon, mug_1)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "hq-task-014"
    say: "Warm up the milk in the microwave"
    expect: {"outcome": "planned", "steps": ["grab(milk)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "roles"]
    note: "corrected - the milk is in a cardboard carton, so it is poured into something first (which container is open) and that is heated; the carton itself does not go in"
  - id: "hq-task-015"
    say: "Pour the coffee into mug 1"
    expect: {"outcome": "planned", "steps": ["pour_into(coffee, mug_1)"]}
    tags: ["language", "pour", "single"]
  - id: "hq-task-016"
    say: "Pour water from the carafe into the drinking glass"
    expect: {"outcome": "planned", "steps": ["pour_into(water_carafe, drinking_glass)"]}
    tags: ["language", "pour", "single", "roles"]
  - id: "hq-task-017"
    say: "Fill the drinking glass from the water cooler"
    expect: {"outcome": "planned", "steps": ["fill(drinking_glass, water_cooler)"]}
    tags: ["language", "fill", "single", "roles"]
  - id: "hq-task-018"
    say: "Fill mug 2 at the water cooler"
    expect: {"outcome": "planned", "steps": ["fill(mug_2, water_cooler)"]}
    tags: ["language", "fill", "single", "roles"]
  - id: "hq-task-019"
    say: "Turn off the projector"
    expect: {"outcome": "planned", "steps": ["turn_off(projector)"]}
    tags: ["language", "switch", "single"]
  - id: "hq-task-020"
    say: "Switch off the manager's desk lamp"
    expect: {"outcome": "planned", "steps": ["turn_off(desk_lamp)"]}
    tags: ["language", "switch", "single", "roles"]
  - id: "hq-task-021"
    say: "Turn on monitor 3"
    expect: {"outcome": "planned", "steps": ["turn_on(monitor_3)"]}
    tags: ["language", "switch", "single"]
  - id: "hq-task-022"
    say: "Switch off the laminator"
    expect: {"outcome": "planned", "steps": ["turn_off(laminator)"]}
    tags: ["language", "switch", "single"]
  - id: "hq-task-023"
    say: "Turn on the shredder"
    expect: {"outcome": "planned", "steps": ["turn_on(shredder)"]}
    tags: ["language", "switch", "single"]
  - id: "hq-task-024"
    say: "Open the cookie jar"
    expect: {"outcome": "planned", "steps": ["open(cookie_jar)"]}
    tags: ["language", "open", "single"]
  - id: "hq-task-025"
    say: "Close the visitor log"
    expect: {"outcome": "planned", "steps": ["close(visitor_log)"]}
    tags: ["language", "close", "single"]
  - id: "hq-task-026"
    say: "Open the filing cabinet"
    expect: {"outcome": "planned", "steps": ["open(filing_cabinet)"]}
    tags: ["language", "open", "single"]
  - id: "hq-task-027"
    say: "Wipe the meeting table"
    expect: {"outcome": "planned", "steps": ["wipe(meeting_table)"]}
    tags: ["language", "wipe", "single"]
  - id: "hq-task-028"
    say: "Clean the reception desk"
    expect: {"outcome": "planned", "steps": ["wipe(reception_desk)"]}
    tags: ["language", "wipe", "single"]
  - id: "hq-task-029"
    say: "Wash mug 1 and mug 2"
    expect: {"outcome": "planned", "steps": ["wash(mug_1)", "wash(mug_2)"]}
    tags: ["language", "wash", "multi"]
  - id: "hq-task-030"
    say: "Throw the brochures in the paper bin"
    expect: {"outcome": "planned", "steps": ["throw(brochures, paper_bin)"]}
    tags: ["language", "throw", "single", "roles"]
  - id: "hq-task-031"
    say: "Water the ficus with the water carafe"
    expect: {"outcome": "planned", "steps": ["pour_into(water_carafe, ficus_plant)"]}
    tags: ["language", "water", "single", "roles"]
  - id: "hq-task-032"
    say: "Water the peace lily with the glass of water from desk 2"
    expect: {"outcome": "planned", "steps": ["grab(glass_of_water)", "pour_into(glass_of_water, peace_lily)"]}
    tags: ["language", "water", "single", "roles"]
  - id: "hq-task-033"
    say: "Find the whiteboard markers"
    expect: {"outcome": "planned", "steps": ["find(whiteboard_markers)"]}
    tags: ["language", "find", "single"]
  - id: "hq-task-034"
    say: "Go to the printer room"
    expect: {"outcome": "planned", "steps": ["walk_to(printer_room)"]}
    tags: ["language", "goto", "single"]
  - id: "hq-task-035"
    say: "Go to reception and wait there"
    expect: {"outcome": "planned", "steps": ["walk_to(reception)", "wait()"]}
    tags: ["language", "goto", "wait", "multi", "coreference"]
  - id: "hq-task-036"
    say: "Push the office chair back under the desk"
    expect: {"outcome": "planned", "steps": ["push(office_chair)"]}
    tags: ["language", "push", "single", "roles"]
  - id: "hq-task-037"
    say: "Pull the waiting chair over to the waiting table"
    expect: {"outcome": "planned", "steps": ["pull(waiting_chair)"]}
    tags: ["language", "pull", "single", "roles"]
  - id: "hq-task-038"
    say: "Press the button on the coffee machine"
    expect: {"outcome": "planned", "steps": ["press(coffee_machine)"]}
    tags: ["language", "press", "single"]
  - id: "hq-task-039"
    say: "Stir the green tea with the teaspoon"
    expect: {"outcome": "planned", "steps": ["stir(green_tea, teaspoon)"]}
    tags: ["language", "stir", "single", "roles"]
  - id: "hq-task-040"
    say: "Shred the brochures"
    expect: {"outcome": "planned", "steps": ["put_in(brochures, shredder)"]}
    tags: ["language", "put", "single", "phrasing"]
    note: "shredding is putting them into the shredder (and running it)"
  - id: "hq-task-041"
    say: "Pick up the whiteboard markers"
    expect: {"outcome": "planned", "steps": ["grab(whiteboard_markers)"]}
    tags: ["language", "pickup", "single"]
  - id: "hq-task-042"
    say: "Leave the kitchenette and go to the meeting room"
    expect: {"outcome": "planned", "steps": ["walk_to(meeting_room)"]}
    tags: ["language", "leave", "goto", "multi"]
  - id: "hq-task-043"
    say: "Take the top paper ream to the printer"
    expect: {"outcome": "planned", "steps": ["grab(paper_ream_2)"]}
    tags: ["language", "fetch", "single", "roles"]
    note: "paper_ream_2 lies on top of paper_ream_1"
  - id: "hq-task-044"
    say: "Carefully bring the glass of water to employee 2"
    expect: {"outcome": "planned", "steps": ["grab(glass_of_water)", "hand_over(glass_of_water, employee_2)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hq-task-045"
    say: "Cut the printout in half with the scissors"
    expect: {"outcome": "planned", "steps": ["grab(scissors)", "cut(printout)"]}
    tags: ["language", "cut", "single", "roles"]
  - id: "hq-task-046"
    say: "Empty the glass of water into the ficus"
    expect: {"outcome": "planned", "steps": ["grab(glass_of_water)", "empty(glass_of_water, ficus_plant)"]}
    tags: ["language", "empty", "water", "single", "roles"]
  - id: "hq-task-047"
    say: "Unplug the printer"
    expect: {"outcome": "planned", "steps": ["plug_out(printer)"]}
    tags: ["language", "plug", "single"]
  - id: "hq-task-048"
    say: "bring me the Cookie Jar"
    expect: {"outcome": "planned", "steps": ["grab(cookie_jar)"]}
    tags: ["language", "fetch", "single", "phrasing"]
  - id: "hq-task-049"
    say: "Pick up the whiteboard markers and drop them"
    expect: {"outcome": "planned", "steps": ["grab(whiteboard_markers)", "drop(whiteboard_markers)"]}
    tags: ["language", "drop", "multi", "coreference"]
  - id: "hq-task-050"
    say: "Press the power button on the projector"
    expect: {"outcome": "planned", "steps": ["press(projector)"]}
    tags: ["language", "press", "single", "phrasing"]
