# seed:office, asked by employee_1. Mugs: coffee_mug_1, mug_1, mug_2. Desks: desk_1,
# desk_2, desk_3, manager_desk, reception_desk. Plants: ficus_plant, peace_lily,
# succulent. Laptops: laptop_1, laptop_2, manager_laptop, reception_computer.
# Documents: binders, budget_report, contract_documents, meeting_notes, printout,
# visitor_log. Phones: conference_phone, reception_phone. Four employees.
world: seed:office
user: employee_1
cases:
  - id: hq-amb-001
    say: "Bring me a mug"
    expect: asked
    slot: object
    tags: [fetch, ambiguous]
    twin: hq-amb-002
  - id: hq-amb-002
    say: "Bring me mug 2"
    expect: planned
    steps: ["grab(mug_2)"]
    tags: [fetch, clear]
    twin: hq-amb-001
  - id: hq-amb-003
    say: "Put the printout on the desk"
    expect: asked
    slot: destination
    tags: [put, ambiguous]
    twin: hq-amb-004
  - id: hq-amb-004
    say: "Put the printout on desk 3"
    expect: planned
    steps: ["put_on(printout, desk_3)"]
    tags: [put, clear]
    twin: hq-amb-003
  - id: hq-amb-005
    say: "Water the plant"
    expect: asked
    slot: object
    tags: [water, ambiguous]
    twin: hq-amb-006
  - id: hq-amb-006
    say: "Water the succulent with the glass of water"
    expect: planned
    steps: ["pour_into(glass_of_water, succulent)"]
    tags: [water, clear, roles]
    twin: hq-amb-005
  - id: hq-amb-007
    say: "Turn off the laptop"
    expect: asked
    slot: object
    tags: [switch, ambiguous]
    twin: hq-amb-008
  - id: hq-amb-008
    say: "Turn off laptop 2"
    expect: planned
    steps: ["turn_off(laptop_2)"]
    tags: [switch, clear]
    twin: hq-amb-007
  - id: hq-amb-009
    say: "Give the documents to the manager"
    expect: asked
    slot: object
    tags: [hand, ambiguous, roles]
    twin: hq-amb-010
  - id: hq-amb-010
    say: "Give the contract documents to the manager"
    expect: planned
    steps: ["hand_over(contract_documents, manager)"]
    tags: [hand, clear, roles]
    twin: hq-amb-009
  - id: hq-amb-011
    say: "Bring the visitor a drink"
    expect: asked
    slot: object
    tags: [fetch, ambiguous, roles]
    twin: hq-amb-012
  - id: hq-amb-012
    say: "Bring the visitor the glass of water"
    expect: planned
    steps: ["grab(glass_of_water)", "hand_over(glass_of_water, visitor_1)"]
    tags: [hand, clear, roles]
    twin: hq-amb-011
  - id: hq-amb-013
    say: "Give it to employee 3"
    expect: asked
    slot: object
    tags: [hand, ambiguous, coreference]
    twin: hq-amb-014
  - id: hq-amb-014
    say: "Give the whiteboard markers to employee 3"
    expect: planned
    steps: ["hand_over(whiteboard_markers, employee_3)"]
    tags: [hand, clear]
    twin: hq-amb-013
  - id: hq-amb-015
    say: "Put the coffee on my desk"
    expect: asked
    slot: destination
    tags: [put, ambiguous]
    twin: hq-amb-016
    note: the graph does not say which desk is employee_1's
  - id: hq-amb-016
    say: "Put the coffee on desk 1"
    expect: planned
    steps: ["put_on(coffee, desk_1)"]
    tags: [put, clear]
    twin: hq-amb-015
  - id: hq-amb-017
    say: "Bring the phone to the manager"
    expect: asked
    slot: object
    tags: [hand, ambiguous]
    twin: hq-amb-018
  - id: hq-amb-018
    say: "Bring the conference phone to the manager"
    expect: planned
    steps: ["grab(conference_phone)", "hand_over(conference_phone, manager)"]
    tags: [hand, clear]
    twin: hq-amb-017
  - id: hq-amb-019
    say: "Hand the budget report to the employee"
    expect: asked
    slot: recipient
    tags: [hand, ambiguous]
    twin: hq-amb-020
  - id: hq-amb-020
    say: "Hand the budget report to employee 4"
    expect: planned
    steps: ["hand_over(budget_report, employee_4)"]
    tags: [hand, clear]
    twin: hq-amb-019
  - id: hq-amb-021
    say: "Bring me a banana"
    expect: asked
    slot: object
    tags: [fetch, missing]
    note: there is no banana in the office
  - id: hq-dlg-001
    say: "Bring me a mug"
    answers: ["the one on desk 1"]
    expect: planned
    steps: ["grab(coffee_mug_1)"]
    tags: [fetch, dialogue, roles]
  - id: hq-dlg-002
    say: "Put the printout on the desk"
    answers: ["the manager's"]
    expect: planned
    steps: ["put_on(printout, manager_desk)"]
    tags: [put, dialogue]
  - id: hq-dlg-003
    say: "Water the plant"
    answers: ["the peace lily"]
    expect: planned
    tags: [water, dialogue]
    note: the water may come from several containers, so no step is fixed
  - id: hq-dlg-004
    say: "Turn off the laptop"
    answers: ["laptop 1"]
    expect: planned
    steps: ["turn_off(laptop_1)"]
    tags: [switch, dialogue]
  - id: hq-dlg-005
    say: "Give the documents to the manager"
    answers: ["the meeting notes"]
    expect: planned
    steps: ["hand_over(meeting_notes, manager)"]
    tags: [hand, dialogue]
  - id: hq-dlg-006
    say: "Bring the visitor a drink"
    answers: ["anything but coffee"]
    expect: planned
    tags: [fetch, dialogue, constraints]
    note: no step is fixed
  - id: hq-dlg-007
    say: "Hand the budget report to the employee"
    answers: ["employee 3"]
    expect: planned
    steps: ["hand_over(budget_report, employee_3)"]
    tags: [hand, dialogue]
  - id: hq-dlg-008
    say: "Put the coffee on my desk"
    answers: ["desk 1 is mine"]
    expect: planned
    steps: ["put_on(coffee, desk_1)"]
    tags: [put, dialogue]
  - id: hq-dlg-009
    say: "Bring the phone to the manager"
    answers: ["the one from reception"]
    expect: planned
    steps: ["hand_over(reception_phone, manager)"]
    tags: [hand, dialogue, roles]
