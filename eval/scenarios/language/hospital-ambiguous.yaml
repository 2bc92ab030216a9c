# seed:hospital, asked by nurse_1. Several patients, rooms, bedside tables, jugs,
# medications and phones: ambiguous / clear twins and answers.
world: seed:hospital
user: nurse_1
scenarios:
  - id: "hosp-amb-001"
    say: "Take the water jug to the patient"
    expect: {"outcome": "asked"}
    tags: ["language", "hand", "ambiguous", "roles"]
    twin: "hosp-amb-002"
    note: "four patients, and three water jugs"
  - id: "hosp-amb-002"
    say: "Take the water jug from the staff kitchen to patient 103"
    expect: {"outcome": "planned", "steps": ["grab(water_jug)", "hand_over(water_jug, patient_103)"]}
    tags: ["language", "hand", "clear", "roles"]
    twin: "hosp-amb-001"
  - id: "hosp-amb-003"
    say: "Fetch the medication"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "hosp-amb-004"
  - id: "hosp-amb-004"
    say: "Fetch the amoxicillin capsules"
    expect: {"outcome": "planned", "steps": ["grab(amoxicillin_capsules)"]}
    tags: ["language", "fetch", "clear"]
    twin: "hosp-amb-003"
  - id: "hosp-amb-005"
    say: "Go to the patient's room"
    expect: {"outcome": "asked"}
    tags: ["language", "goto", "ambiguous"]
    twin: "hosp-amb-006"
  - id: "hosp-amb-006"
    say: "Go to room 102"
    expect: {"outcome": "planned", "steps": ["walk_to(room_102)"]}
    tags: ["language", "goto", "clear"]
    twin: "hosp-amb-005"
  - id: "hosp-amb-007"
    say: "Put the gauze pads on the bedside table"
    expect: {"outcome": "asked", "slot": "destination"}
    tags: ["language", "put", "ambiguous"]
    twin: "hosp-amb-008"
  - id: "hosp-amb-008"
    say: "Put the gauze pads on the bedside table in room 105"
    expect: {"outcome": "planned", "steps": ["put_on(gauze_pads, bedside_table_105)"]}
    tags: ["language", "put", "clear", "roles"]
    twin: "hosp-amb-007"
  - id: "hosp-amb-009"
    say: "Hand patient 101 the plastic cup"
    expect: {"outcome": "planned", "steps": ["hand_over(plastic_cup_101, patient_101)"]}
    tags: ["language", "hand", "clear", "roles"]
  - id: "hosp-amb-010"
    say: "Give the patient a cup"
    expect: {"outcome": "asked"}
    tags: ["language", "hand", "ambiguous", "roles"]
    twin: "hosp-amb-011"
  - id: "hosp-amb-011"
    say: "Give patient 103 the empty cup"
    expect: {"outcome": "planned", "steps": ["hand_over(empty_cup_103, patient_103)"]}
    tags: ["language", "hand", "clear", "roles"]
    twin: "hosp-amb-010"
  - id: "hosp-amb-012"
    say: "Bring me a cup"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "hosp-amb-013"
    note: "the paper cups, the plastic cup in 101, the empty cup and the pill cup of 103"
  - id: "hosp-amb-013"
    say: "Bring me a paper cup"
    expect: {"outcome": "planned", "steps": ["grab(paper_cups)"]}
    tags: ["language", "fetch", "clear"]
    twin: "hosp-amb-012"
    note: "the paper cups are one stack in the graph"
  - id: "hosp-amb-014"
    say: "Bring me the apple juice"
    expect: {"outcome": "planned", "steps": ["grab(apple_juice)"]}
    tags: ["language", "fetch", "clear"]
  - id: "hosp-amb-015"
    say: "Bring me the glasses"
    expect: {"outcome": "planned", "steps": ["grab(reading_glasses_103)"]}
    tags: ["language", "fetch", "clear"]
    note: "the reading glasses are the only glasses (the drinking glass is not \"the glasses\")"
  - id: "hosp-amb-016"
    say: "Bring me a thermometer"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "missing"]
    note: "there is no thermometer in this hospital's graph"
  - id: "hosp-amb-017"
    say: "Bring me the meal tray"
    expect: {"outcome": "asked", "slot": "object"}
    tags: ["language", "fetch", "ambiguous"]
    twin: "hosp-amb-018"
    note: "two meal trays (102 and 104)"
  - id: "hosp-amb-018"
    say: "Bring me meal tray 104"
    expect: {"outcome": "planned", "steps": ["grab(meal_tray_104)"]}
    tags: ["language", "fetch", "clear"]
    twin: "hosp-amb-017"
  - id: "hosp-dlg-001"
    say: "Fetch the medication"
    answers: ["the paracetamol"]
    expect: {"outcome": "planned", "steps": ["grab(paracetamol_tablets)"]}
    tags: ["language", "fetch", "dialogue"]
  - id: "hosp-dlg-002"
    say: "Go to the patient's room"
    answers: ["room 103"]
    expect: {"outcome": "planned", "steps": ["walk_to(room_103)"]}
    tags: ["language", "goto", "dialogue"]
  - id: "hosp-dlg-003"
    say: "Put the gauze pads on the bedside table"
    answers: ["the one in room 101"]
    expect: {"outcome": "planned", "steps": ["put_on(gauze_pads, bedside_table_101)"]}
    tags: ["language", "put", "dialogue", "roles"]
  - id: "hosp-dlg-004"
    say: "Bring me a cup"
    answers: ["a paper one from the staff kitchen"]
    expect: {"outcome": "planned", "steps": ["grab(paper_cups)"]}
    tags: ["language", "fetch", "dialogue", "roles"]
  - id: "hosp-dlg-005"
    say: "Take the water jug to the patient"
    answers: ["the jug in the staff kitchen, for patient 105", "the jug in the staff kitchen, for patient 105"]
    expect: {"outcome": "planned", "steps": ["grab(water_jug)", "hand_over(water_jug, patient_105)"]}
    tags: ["language", "hand", "dialogue"]
    note: "each answer names both the jug and the patient, whichever is asked first"
  - id: "hosp-dlg-006"
    say: "Bring me the meal tray"
    answers: ["104"]
    expect: {"outcome": "planned", "steps": ["grab(meal_tray_104)"]}
    tags: ["language", "fetch", "dialogue"]
    note: "answered with the tray's number, not its option number"
