# seed:hospital, asked by nurse_1 (at the nurse station). Patients 101, 102, 103,
# 105 (room 104's bed is empty); a visitor and a visitor's child in room 105.
# Numbered names: "room 105" is room_105, "patient 102" is patient_102.
world: seed:hospital
user: nurse_1
scenarios:
  - id: "hosp-rounds-001"
    say: "Hand me my coffee"
    expect: {"outcome": "planned", "steps": ["grab(nurse_coffee)", "hand_over(nurse_coffee, nurse_1)"]}
    tags: ["language", "hand", "single"]
  - id: "hosp-rounds-002"
    say: "Bring me the patient charts"
    expect: {"outcome": "planned", "steps": ["grab(patient_charts)"]}
    tags: ["language", "fetch", "single"]
  - id: "hosp-rounds-003"
    say: "Fetch the paracetamol tablets from the medication cart"
    expect: {"outcome": "planned", "steps": ["open(medication_cart)", "grab(paracetamol_tablets)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "hosp-rounds-004"
    say: "Bring the reading glasses to the patient in room 103"
    expect: {"outcome": "planned", "steps": ["grab(reading_glasses_103)", "hand_over(reading_glasses_103, patient_103)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hosp-rounds-005"
    say: "Give the teddy bear to the child in room 105, gently"
    expect: {"outcome": "planned", "steps": ["grab(teddy_bear_105)", "hand_over(teddy_bear_105, visitor_child)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hosp-rounds-006"
    say: "Give patient 102 the drinking glass"
    expect: {"outcome": "planned", "steps": ["hand_over(drinking_glass_102, patient_102)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hosp-rounds-007"
    say: "Bring the walking frame to room 102"
    expect: {"outcome": "planned", "steps": ["grab(walking_frame)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "hosp-rounds-008"
    say: "Put the blanket stack on the linen trolley"
    expect: {"outcome": "planned", "steps": ["grab(blanket_stack)", "put_on(blanket_stack, linen_trolley)"]}
    tags: ["language", "put", "single"]
  - id: "hosp-rounds-009"
    say: "Put the gauze pads on the crash cart"
    expect: {"outcome": "planned", "steps": ["put_on(gauze_pads, crash_cart)"]}
    tags: ["language", "put", "single"]
  - id: "hosp-rounds-010"
    say: "Take meal tray 104 to room 104 and put it on the bedside table"
    expect: {"outcome": "planned", "steps": ["grab(meal_tray_104)", "put_on(meal_tray_104, bedside_table_104)"]}
    tags: ["language", "put", "multi", "coreference", "roles"]
  - id: "hosp-rounds-011"
    say: "Put the hot tea on the bedside table in room 102"
    expect: {"outcome": "planned", "steps": ["grab(hot_tea)", "put_on(hot_tea, bedside_table_102)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "hosp-rounds-012"
    say: "Warm up the soup for the patient in 102"
    expect: {"outcome": "planned", "steps": ["put_in(soup_102, microwave)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "roles"]
  - id: "hosp-rounds-013"
    say: "Pour water from the jug into the glass in room 102"
    expect: {"outcome": "planned", "steps": ["pour_into(water_jug_102, drinking_glass_102)"]}
    tags: ["language", "pour", "single", "roles"]
    note: "the jug in room 102 is water_jug_102"
  - id: "hosp-rounds-014"
    say: "Pour some apple juice into the empty cup in room 103"
    expect: {"outcome": "planned", "steps": ["pour_into(apple_juice, empty_cup_103)"]}
    tags: ["language", "pour", "single", "roles"]
  - id: "hosp-rounds-015"
    say: "Open the medication cart"
    expect: {"outcome": "planned", "steps": ["open(medication_cart)"]}
    tags: ["language", "open", "single"]
  - id: "hosp-rounds-016"
    say: "Close the linen trolley"
    expect: {"outcome": "planned", "steps": ["close(linen_trolley)"]}
    tags: ["language", "close", "single"]
  - id: "hosp-rounds-017"
    say: "Open the kitchen fridge and take out the apple juice"
    expect: {"outcome": "planned", "steps": ["open(kitchen_fridge)", "grab(apple_juice)"]}
    tags: ["language", "open", "fetch", "multi"]
  - id: "hosp-rounds-018"
    say: "Turn off the ward computer"
    expect: {"outcome": "planned", "steps": ["turn_off(ward_computer)"]}
    tags: ["language", "switch", "single"]
  - id: "hosp-rounds-019"
    say: "Switch the kettle off"
    expect: {"outcome": "planned", "steps": ["turn_off(kettle)"]}
    tags: ["language", "switch", "single", "phrasing"]
  - id: "hosp-rounds-020"
    say: "Wipe the nurse station desk"
    expect: {"outcome": "planned", "steps": ["wipe(nurse_station_desk)"]}
    tags: ["language", "wipe", "single"]
  - id: "hosp-rounds-021"
    say: "Clean the overbed table in room 102"
    expect: {"outcome": "planned", "steps": ["wipe(overbed_table_102)"]}
    tags: ["language", "wipe", "single", "roles"]
  - id: "hosp-rounds-022"
    say: "Sanitize the bedside table in room 104 with the hand sanitizer"
    expect: {"outcome": "planned", "steps": ["wipe(bedside_table_104)"]}
    tags: ["language", "wipe", "single", "roles", "phrasing"]
  - id: "hosp-rounds-023"
    say: "Find the bandage scissors"
    expect: {"outcome": "planned", "steps": ["find(bandage_scissors)"]}
    tags: ["language", "find", "single"]
  - id: "hosp-rounds-024"
    say: "Go to room 105"
    expect: {"outcome": "planned", "steps": ["walk_to(room_105)"]}
    tags: ["language", "goto", "single"]
  - id: "hosp-rounds-025"
    say: "Go to the pharmacy and wait there"
    expect: {"outcome": "planned", "steps": ["walk_to(pharmacy)", "wait()"]}
    tags: ["language", "goto", "wait", "multi", "coreference"]
  - id: "hosp-rounds-026"
    say: "Push the meal trolley out to the ward corridor"
    # a push moves a thing where it stands; to another room only what is carried goes
    expect: {"outcome": "refused"}
    tags: ["language", "push", "single", "roles"]
  - id: "hosp-rounds-027"
    say: "Bring the juice box to the visitor"
    expect: {"outcome": "planned", "steps": ["grab(juice_box_105)", "hand_over(juice_box_105, visitor_1)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hosp-rounds-028"
    say: "Put a paper cup on the bedside table in room 101"
    expect: {"outcome": "planned", "steps": ["put_on(paper_cups, bedside_table_101)"]}
    tags: ["language", "put", "single", "roles"]
    note: "the paper cups are one stack in the graph (paper_cups)"
  - id: "hosp-rounds-029"
    say: "Bring the blanket from the supply room to room 104 and put it on the bed"
    expect: {"outcome": "planned", "steps": ["grab(blanket_stack)", "put_on(blanket_stack, hospital_bed_104)"]}
    tags: ["language", "put", "multi", "coreference", "roles"]
  - id: "hosp-rounds-030"
    say: "Open the medication cart, take out the paracetamol tablets, close it, and hand them to me"
    expect: {"outcome": "planned", "steps": ["open(medication_cart)", "grab(paracetamol_tablets)", "close(medication_cart)", "hand_over(paracetamol_tablets, nurse_1)"]}
    tags: ["language", "open", "close", "hand", "multi", "coreference"]
  - id: "hosp-rounds-031"
    say: "Wipe the overbed table in room 102, then put the meal tray back on it"
    expect: {"outcome": "planned", "steps": ["wipe(overbed_table_102)", "put_on(meal_tray_102, overbed_table_102)"]}
    tags: ["language", "wipe", "put", "multi", "coreference"]
  - id: "hosp-rounds-032"
    say: "Stir the soup in room 102 with the spoon"
    expect: {"outcome": "planned", "steps": ["stir(soup_102, spoon_102)"]}
    tags: ["language", "stir", "single", "roles"]
  - id: "hosp-rounds-033"
    say: "Pass the hand sanitizer to the visitor"
    expect: {"outcome": "planned", "steps": ["hand_over(hand_sanitizer, visitor_1)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "hosp-rounds-034"
    say: "Fold the blanket in room 104 and put it on the supply shelf"
    expect: {"outcome": "planned", "steps": ["put_on(blanket_104, supply_shelf)"]}
    tags: ["language", "put", "multi", "roles"]
    note: "the blanket is already folded"
  - id: "hosp-rounds-035"
    say: "Take the gauze pads to room 101, then come back to the nurse station"
    expect: {"outcome": "planned", "steps": ["grab(gauze_pads)", "walk_to(nurse_station)"]}
    tags: ["language", "fetch", "goto", "multi"]
  - id: "hosp-rounds-036"
    say: "Bring me the desk phone"
    expect: {"outcome": "planned", "steps": ["grab(desk_phone)"]}
    tags: ["language", "fetch", "single"]
  - id: "hosp-rounds-037"
    say: "Heat the hot tea in the microwave for 30 seconds, then put it on patient 103's bedside table"
    expect: {"outcome": "planned", "steps": ["put_in(hot_tea, microwave)", "turn_on(microwave)", "put_on(hot_tea, bedside_table_103)"]}
    tags: ["language", "heat", "put", "multi", "coreference", "roles"]
  - id: "hosp-rounds-038"
    say: "Put patient 103's glasses in the drawer of her bedside table"
    expect: {"outcome": "asked"}
    tags: ["language", "put", "missing"]
    note: "the bedside tables are surfaces with no drawer in the graph"
  - id: "hosp-rounds-039"
    say: "Fill the paper cup from the water jug in the staff kitchen and take it to patient 101"
    expect: {"outcome": "planned", "steps": ["hand_over(paper_cups, patient_101)"]}
    tags: ["language", "fill", "hand", "multi", "coreference", "roles"]
    note: "filling may be written fill(paper_cups, water_jug) or pour_into(water_jug, paper_cups); only the hand-over is fixed"
  - id: "hosp-rounds-040"
    say: "Look for the wheelchair"
    expect: {"outcome": "planned", "steps": ["find(wheelchair)"]}
    tags: ["language", "find", "single", "phrasing"]
