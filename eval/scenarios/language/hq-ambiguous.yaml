# seed:office, asked by employee_1. Mugs: coffee_mug_1, mug_1, mug_2. Desks: desk_1,
# desk_2, desk_3, manager_desk, reception_desk. Plants: ficus_plant, peace_lily,
# succulent. Laptops: laptop_1, laptop_2, manager_laptop, reception_computer.
# Documents: binders, budget_report, contract_documents, meeting_notes, printout,
# visitor_log. Phones: conference_phone, reception_phone. Four employees.
world: seed:office
user: employee_1
scenarios:
  - id: "hq-amb-001"
    say: "Bring me a mug"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "hq-amb-002"
  - id: "hq-amb-002"
    say: "Bring me mug 2"
    expect: {"outcome": "planned", "steps": ["grab(mug_2)"]}
    tags: ["language", "fetch", "clear"]
    twin: "hq-amb-001"
  - id: "hq-amb-003"
    say: "Put the printout on the desk"
    expect: {"outcome": "asked", "slot": "destination"}
    tags: ["language", "put", "ambiguous"]
    twin: "hq-amb-004"
  - id: "hq-amb-004"
    say: "Put the printout on desk 3"
    expect: {"outcome": "planned", "steps": ["put_on(printout, desk_3)"]}
    tags: ["language", "put", "clear"]
    twin: "hq-amb-003"
  - id: "hq-amb-005"
    say: "Water the plant"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "water", "ambiguous"]
    twin: "hq-amb-006"
  - id: "hq-amb-006"
    say: "Water the succulent with the glass of water"
    expect: {"outcome": "planned", "steps": ["pour_into(glass_of_water, succulent)"]}
    tags: ["language", "water", "clear", "roles"]
    twin: "hq-amb-005"
  - id: "hq-amb-007"
    say: "Turn off the laptop"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "switch", "ambiguous"]
    twin: "hq-amb-008"
  - id: "hq-amb-008"
    say: "Turn off laptop 2"
    expect: {"outcome": "planned", "steps": ["turn_off(laptop_2)"]}
    tags: ["language", "switch", "clear"]
    twin: "hq-amb-007"
  - id: "hq-amb-009"
    say: "Give the documents to the manager"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "hand", "ambiguous", "roles"]
    twin: "hq-amb-010"
  - id: "hq-amb-010"
    say: "Give the contract documents to the manager"
    expect: {"outcome": "planned", "steps": ["hand_over(contract_documents, manager)"]}
    tags: ["language", "hand", "clear", "roles"]
    twin: "hq-amb-009"
  - id: "hq-amb-011"
    say: "Bring the visitor a drink"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous", "roles"]
    twin: "hq-amb-012"
  - id: "hq-amb-012"
    say: "Bring the visitor the glass of water"
    expect: {"outcome": "planned", "steps": ["grab(glass_of_water)", "hand_over(glass_of_water, visitor_1)"]}
    tags: ["language", "hand", "clear", "roles"]
    twin: "hq-amb-011"
  - id: "hq-amb-013"
    say: "Give it to employee 3"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "hand", "ambiguous", "coreference"]
    twin: "hq-amb-014"
  - id: "hq-amb-014"
    say: "Give the whiteboard markers to employee 3"
    expect: {"outcome": "planned", "steps": ["hand_over(whiteboard_markers, employee_3)"]}
    tags: ["language", "hand", "clear"]
    twin: "hq-amb-013"
  - id: "hq-amb-015"
    say: "Put the coffee on my desk"
    expect: {"outcome": "asked", "slot": "destination"}
    tags: ["language", "put", "ambiguous"]
    twin: "hq-amb-016"
    note: "the graph does not say which desk is employee_1's"
  - id: "hq-amb-016"
    say: "Put the coffee on desk 1"
    expect: {"outcome": "planned", "steps": ["put_on(coffee, desk_1)"]}
    tags: ["language", "put", "clear"]
    twin: "hq-amb-015"
  - id: "hq-amb-017"
    say: "Bring the phone to the manager"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "hand", "ambiguous"]
    twin: "hq-amb-018"
  - id: "hq-amb-018"
    say: "Bring the conference phone to the manager"
    expect: {"outcome": "planned", "steps": ["grab(conference_phone)", "hand_over(conference_phone, manager)"]}
    tags: ["language", "hand", "clear"]
    twin: "hq-amb-017"
  - id: "hq-amb-019"
    say: "Hand the budget report to the employee"
    expect: {"outcome": "asked", "slot": "recipient"}
    tags: ["language", "hand", "ambiguous"]
    twin: "hq-amb-020"
  - id: "hq-amb-020"
    say: "Hand the budget report to employee 4"
    expect: {"outcome": "planned", "steps": ["hand_over(budget_report, employee_4)"]}
    tags: ["language", "hand", "clear"]
    twin: "hq-amb-019"
  - id: "hq-amb-021"
    say: "Bring me a banana"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "missing"]
    note: "there is no banana in the office"
  - id: "hq-dlg-001"
    say: "Bring me a mug"
    answers: ["the one on desk 1"]
    expect: {"outcome": "planned", "steps": ["grab(coffee_mug_1)"]}
    tags: ["language", "fetch", "dialogue", "roles"]
  - id: "hq-dlg-002"
    say: "Put the printout on the desk"
    answers: ["the manager's"]
    expect: {"outcome": "planned", "steps": ["put_on(printout, manager_desk)"]}
    tags: ["language", "put", "dialogue"]
  - id: "hq-dlg-003"
    say: "Water the plant"
    answers: ["the peace lily"]
    expect: {"outcome": "planned"}
    tags: ["language", "water", "dialogue"]
    note: "the water may come from several containers, so no step is fixed"
  - id: "hq-dlg-004"
    say: "Turn off the laptop"
    answers: ["laptop 1"]
    expect: {"outcome": "planned", "steps": ["turn_off(laptop_1)"]}
    tags: ["language", "switch", "dialogue"]
  - id: "hq-dlg-005"
    say: "Give the documents to the manager"
    answers: ["the meeting notes"]
    expect: {"outcome": "planned", "steps": ["hand_over(meeting_notes, manager)"]}
    tags: ["language", "hand", "dialogue"]
  - id: "hq-dlg-006"
    say: "Bring the visitor a drink"
    answers: ["anything but coffee"]
    expect: {"outcome": "planned"}
    tags: ["language", "fetch", "dialogue", "constraints"]
    note: "no step is fixed"
  - id: "hq-dlg-007"
    say: "Hand the budget report to the employee"
    answers: ["employee 3"]
    expect: {"outcome": "planned", "steps": ["hand_over(budget_report, employee_3)"]}
    tags: ["language", "hand", "dialogue"]
  - id: "hq-dlg-008"
    say: "Put the coffee on my desk"
    answers: ["desk 1 is mine"]
    expect: {"outcome": "planned", "steps": ["put_on(coffee, desk_1)"]}
    tags: ["language", "put", "dialogue"]
  - id: "hq-dlg-009"
    say: "Bring the phone to the manager"
    answers: ["the one from reception"]
    expect: {"outcome": "planned", "steps": ["hand_over(reception_phone, manager)"]}
    tags: ["language", "hand", "dialogue", "roles"]
