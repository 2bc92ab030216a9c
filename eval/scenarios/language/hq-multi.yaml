# seed:office, asked by employee_1. Several steps, references back, constraints.
world: seed:office
user: employee_1
scenarios:
  - id: "hq-multi-001"
    say: "Take mug 1, wash it, fill it at the water cooler and bring it to me"
    expect: {"outcome": "planned", "steps": ["wash(mug_1)", "fill(mug_1, water_cooler)"]}
    tags: ["language", "wash", "fill", "fetch", "multi", "coreference"]
  - id: "hq-multi-002"
    say: "Turn off the projector and the conference phone, then bring the meeting notes to the manager"
    expect: {"outcome": "planned", "steps": ["turn_off(projector)", "turn_off(conference_phone)", "hand_over(meeting_notes, manager)"]}
    tags: ["language", "switch", "hand", "multi"]
  - id: "hq-multi-003"
    say: "Open the fridge, take out the milk and close it again"
    expect: {"outcome": "planned", "steps": ["open(fridge)", "grab(milk)", "close(fridge)"]}
    tags: ["language", "open", "fetch", "close", "multi", "coreference"]
  - id: "hq-multi-004"
    say: "Wash mug 1, then put the same one on desk 1"
    expect: {"outcome": "planned", "steps": ["wash(mug_1)", "put_on(mug_1, desk_1)"]}
    tags: ["language", "wash", "put", "multi", "coreference"]
  - id: "hq-multi-005"
    say: "Put the budget report in the filing cabinet and close it"
    expect: {"outcome": "planned", "steps": ["put_in(budget_report, filing_cabinet)", "close(filing_cabinet)"]}
    tags: ["language", "put", "close", "multi", "coreference"]
  - id: "hq-multi-006"
    say: "Pour the coffee into mug 2 and take it to employee 4"
    expect: {"outcome": "planned", "steps": ["pour_into(coffee, mug_2)", "hand_over(mug_2, employee_4)"]}
    tags: ["language", "pour", "hand", "multi", "coreference"]
    note: "\"it\" is the mug of coffee"
  - id: "hq-multi-007"
    say: "After you turn on monitor 3, bring the headphones to me"
    expect: {"outcome": "planned", "steps": ["turn_on(monitor_3)", "grab(headphones)"]}
    tags: ["language", "switch", "fetch", "multi"]
  - id: "hq-multi-008"
    say: "Before you leave the manager's office, switch off the desk lamp"
    expect: {"outcome": "planned", "steps": ["turn_off(desk_lamp)"]}
    tags: ["language", "switch", "leave", "constraints"]
  - id: "hq-multi-009"
    say: "Move the succulent from desk 3 to the reception desk"
    expect: {"outcome": "planned", "steps": ["grab(succulent)", "put_on(succulent, reception_desk)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "hq-multi-010"
    say: "Put the scissors next to the contract documents"
    expect: {"outcome": "planned", "steps": ["grab(scissors)", "put_on(scissors, desk_2)"]}
    tags: ["language", "put", "single", "roles"]
    note: "the contract documents are on desk 2"
  - id: "hq-multi-011"
    say: "Collect the whiteboard markers and the meeting notes and put them on desk 3"
    expect: {"outcome": "planned", "steps": ["put_on(whiteboard_markers, desk_3)", "put_on(meeting_notes, desk_3)"]}
    tags: ["language", "put", "multi", "coreference"]
  - id: "hq-multi-012"
    say: "Turn off laptop 2 before you pour the glass of water on the succulent"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop_2)", "pour_into(glass_of_water, succulent)"]}
    tags: ["language", "switch", "water", "multi", "constraints"]
  - id: "hq-multi-013"
    say: "Clean the meeting table without touching the projector"
    expect: {"outcome": "planned", "steps": ["wipe(meeting_table)"]}
    tags: ["language", "wipe", "constraints"]
  - id: "hq-multi-014"
    say: "Bring me the coffee, but don't use mug 1"
    expect: {"outcome": "planned", "steps": ["grab(coffee)"]}
    tags: ["language", "fetch", "constraints"]
  - id: "hq-multi-015"
    say: "Turn off the printer and the laminator"
    expect: {"outcome": "planned", "steps": ["turn_off(printer)", "turn_off(laminator)"]}
    tags: ["language", "switch", "multi"]
  - id: "hq-multi-016"
    say: "Get the paper cutter and put it in the filing cabinet"
    expect: {"outcome": "planned", "steps": ["grab(paper_cutter)", "put_in(paper_cutter, filing_cabinet)"]}
    tags: ["language", "put", "multi", "coreference"]
  - id: "hq-multi-017"
    say: "Take the framed photo and the glass trophy to the reception desk, gently"
    expect: {"outcome": "planned", "steps": ["put_on(framed_photo, reception_desk)", "put_on(glass_trophy, reception_desk)"]}
    tags: ["language", "put", "multi", "roles"]
  - id: "hq-multi-018"
    say: "First take the printout from the printer room, then put it on the meeting table, and finally switch off the projector"
    expect: {"outcome": "planned", "steps": ["grab(printout)", "put_on(printout, meeting_table)", "turn_off(projector)"]}
    tags: ["language", "fetch", "put", "switch", "multi", "coreference"]
  - id: "hq-multi-019"
    say: "Open the cookie jar, take it to the meeting room and put it on the table there"
    expect: {"outcome": "planned", "steps": ["open(cookie_jar)", "put_on(cookie_jar, meeting_table)"]}
    tags: ["language", "open", "put", "multi", "coreference"]
    note: "\"the table there\" is the meeting table"
  - id: "hq-multi-020"
    say: "Warm up the milk, pour it into mug 2, and stir it with the teaspoon"
    expect: {"outcome": "planned", "steps": ["pour_into(milk, mug_2)", "put_in(mug_2, microwave)", "turn_on(microwave)"]}
    tags: ["language", "heat", "pour", "stir", "multi", "coreference", "roles"]
    note: "corrected - the milk is in a cardboard carton, so it goes into mug 2 first and the mug is heated; the stir may be written stir(mug_2, teaspoon) or stir(milk, teaspoon), so it is not fixed"
  - id: "hq-multi-021"
    say: "Switch off all the screens on desk 1"
    expect: {"outcome": "planned", "steps": ["turn_off(monitor_1)"]}
    tags: ["language", "switch", "single", "roles"]
    note: "desk 1 holds monitor_1 and laptop_1, both on"
  - id: "hq-multi-022"
    say: "Throw away the brochures and then wipe the waiting table"
    expect: {"outcome": "planned", "steps": ["throw(brochures, paper_bin)", "wipe(waiting_table)"]}
    tags: ["language", "throw", "wipe", "multi"]
