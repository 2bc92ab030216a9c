# ward (inventory), asked by nurse_1 (at the nurse station) unless a case says the
# patient (patient_1, in the patient room) asks. Fetching, handing over, sharps,
# the staff kitchen, cleaning, moving equipment, the call button.
world: ward
user: nurse_1
scenarios:
  - id: "ward-care-001"
    say: "Bring me the thermometer"
    expect: {"outcome": "planned", "steps": ["grab(thermometer)"]}
    tags: ["language", "fetch", "single"]
  - id: "ward-care-002"
    say: "Hand me the patient chart"
    expect: {"outcome": "planned", "steps": ["grab(patient_chart)", "hand_over(patient_chart, nurse_1)"]}
    tags: ["language", "hand", "single"]
  - id: "ward-care-003"
    say: "Give the patient her glasses"
    expect: {"outcome": "planned", "steps": ["grab(glasses)", "hand_over(glasses, patient_1)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "ward-care-004"
    say: "Pass the hearing aid to the patient"
    expect: {"outcome": "planned", "steps": ["hand_over(hearing_aid, patient_1)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "ward-care-005"
    say: "Give the patient the water bottle"
    expect: {"outcome": "planned", "steps": ["hand_over(water_bottle, patient_1)"]}
    tags: ["language", "hand", "single", "roles"]
  - id: "ward-care-006"
    say: "Bring the medical gloves to me"
    expect: {"outcome": "planned", "steps": ["grab(medical_gloves)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "ward-care-007"
    say: "Take the bandage to the patient's room"
    expect: {"outcome": "planned", "steps": ["grab(bandage)"]}
    tags: ["language", "fetch", "single", "roles"]
  - id: "ward-care-008"
    say: "Put the syringe in the sharps container"
    expect: {"outcome": "planned", "steps": ["grab(syringe)", "put_in(syringe, sharps_container)"]}
    tags: ["language", "put", "single"]
  - id: "ward-care-009"
    say: "Put the scalpel in the sharps container, carefully"
    expect: {"outcome": "planned", "steps": ["put_in(scalpel, sharps_container)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "ward-care-010"
    say: "Bring the patient's medication to the station desk"
    expect: {"outcome": "planned", "steps": ["grab(medication)", "put_on(medication, station_desk)"]}
    tags: ["language", "put", "single", "roles"]
  - id: "ward-care-011"
    say: "Warm up the soup in the microwave"
    expect: {"outcome": "planned", "steps": ["pour_into(soup, mug)", "put_in(mug, microwave)", "turn_on(microwave)"]}
    tags: ["language", "heat", "single", "roles"]
  - id: "ward-care-012"
    say: "Toast the bread slice"
    expect: {"outcome": "planned", "steps": ["put_in(bread_slice, toaster)", "turn_on(toaster)"]}
    tags: ["language", "heat", "single"]
  - id: "ward-care-013"
    say: "Make some toast for the patient"
    expect: {"outcome": "planned", "steps": ["put_in(bread_slice, toaster)", "turn_on(toaster)"]}
    tags: ["language", "heat", "single", "phrasing"]
  - id: "ward-care-014"
    say: "Heat the soup for 90 seconds and bring it to the patient"
    expect: {"outcome": "planned", "steps": ["pour_into(soup, mug)", "put_in(mug, microwave)", "turn_on(microwave)", "grab(mug)"]}
    tags: ["language", "heat", "fetch", "multi", "coreference", "roles"]
  - id: "ward-care-015"
    say: "Boil the kettle"
    expect: {"outcome": "planned", "steps": ["turn_on(kettle)"]}
    tags: ["language", "heat", "switch", "single"]
  - id: "ward-care-016"
    say: "Fill the kettle at the tap"
    expect: {"outcome": "planned", "steps": ["fill(kettle, faucet)"]}
    tags: ["language", "fill", "single", "roles"]
  - id: "ward-care-017"
    say: "Fill the mug with water from the faucet"
    expect: {"outcome": "planned", "steps": ["fill(mug, faucet)"]}
    tags: ["language", "fill", "single", "roles"]
  - id: "ward-care-018"
    say: "Pour the milk into the mug"
    expect: {"outcome": "planned", "steps": ["pour_into(milk, mug)"]}
    tags: ["language", "pour", "single"]
  - id: "ward-care-019"
    say: "Empty the cup into the sink"
    expect: {"outcome": "planned", "steps": ["grab(cup)", "empty(cup, sink)"]}
    tags: ["language", "empty", "single", "roles"]
  - id: "ward-care-020"
    say: "Wash the plate"
    expect: {"outcome": "planned", "steps": ["wash(plate)"]}
    tags: ["language", "wash", "single"]
  - id: "ward-care-021"
    say: "Rinse the spoon"
    expect: {"outcome": "planned", "steps": ["wash(spoon)"]}
    tags: ["language", "wash", "single", "phrasing"]
  - id: "ward-care-022"
    say: "Wipe the bedside table with the disinfectant"
    expect: {"outcome": "planned", "steps": ["wipe(bedside_table)"]}
    tags: ["language", "wipe", "single", "roles"]
  - id: "ward-care-023"
    say: "Clean the station desk"
    expect: {"outcome": "planned", "steps": ["wipe(station_desk)"]}
    tags: ["language", "wipe", "single"]
  - id: "ward-care-024"
    say: "Throw the used gloves in the clinical waste bin"
    expect: {"outcome": "planned", "steps": ["throw(medical_gloves, clinical_waste_bin)"]}
    tags: ["language", "throw", "single", "roles"]
  - id: "ward-care-025"
    say: "Push the wheelchair to the bed"
    expect: {"outcome": "planned", "steps": ["push(wheelchair)"]}
    tags: ["language", "push", "single", "roles"]
  - id: "ward-care-026"
    say: "Pull the IV stand a little closer to the bed"
    expect: {"outcome": "planned", "steps": ["pull(iv_stand)"]}
    tags: ["language", "pull", "single", "roles"]
  - id: "ward-care-027"
    user: "patient_1"
    say: "Press the call button for me"
    expect: {"outcome": "planned", "steps": ["press(call_button)"]}
    tags: ["language", "press", "single"]
  - id: "ward-care-028"
    say: "Open the cabinet"
    expect: {"outcome": "planned", "steps": ["open(cabinet)"]}
    tags: ["language", "open", "single"]
  - id: "ward-care-029"
    say: "Close the fridge"
    expect: {"outcome": "planned", "steps": ["close(fridge)"]}
    tags: ["language", "close", "single"]
  - id: "ward-care-030"
    say: "Find the thermometer"
    expect: {"outcome": "planned", "steps": ["find(thermometer)"]}
    tags: ["language", "find", "single"]
  - id: "ward-care-031"
    say: "Go to the staff kitchen"
    expect: {"outcome": "planned", "steps": ["walk_to(staff_kitchen)"]}
    tags: ["language", "goto", "single"]
  - id: "ward-care-032"
    say: "Leave the patient room and wait at the nurse station"
    expect: {"outcome": "planned", "steps": ["walk_to(nurse_station)", "wait()"]}
    tags: ["language", "leave", "wait", "multi"]
  - id: "ward-care-033"
    say: "Stir the soup"
    expect: {"outcome": "planned", "steps": ["stir(soup, spoon)"]}
    note: "no tool said: the spoon there, said in the plan's assumptions"
    tags: ["language", "stir", "single"]
  - id: "ward-care-034"
    say: "Stir the coffee with the spoon"
    expect: {"outcome": "planned", "steps": ["stir(coffee, spoon)"]}
    tags: ["language", "stir", "single", "roles"]
  - id: "ward-care-035"
    say: "Blow out the candle"
    expect: {"outcome": "planned", "steps": ["extinguish(candle)"]}
    tags: ["language", "light", "single"]
  - id: "ward-care-036"
    say: "Bring the patient a yogurt and a spoon"
    expect: {"outcome": "planned", "steps": ["grab(yogurt)", "grab(spoon)"]}
    tags: ["language", "fetch", "multi", "roles"]
  - id: "ward-care-037"
    say: "Get the milk out of the fridge, pour some into the mug and put it back"
    expect: {"outcome": "planned", "steps": ["grab(milk)", "pour_into(milk, mug)", "put_in(milk, fridge)"]}
    tags: ["language", "fetch", "pour", "put", "multi", "coreference"]
  - id: "ward-care-038"
    say: "Wash the mug, then fill it at the tap and give it to the patient"
    expect: {"outcome": "planned", "steps": ["wash(mug)", "fill(mug, faucet)", "hand_over(mug, patient_1)"]}
    tags: ["language", "wash", "fill", "hand", "multi", "coreference"]
  - id: "ward-care-039"
    say: "Put the thermometer and the bandage on the medical cart"
    expect: {"outcome": "planned", "steps": ["put_on(thermometer, medical_cart)", "put_on(bandage, medical_cart)"]}
    tags: ["language", "put", "multi"]
  - id: "ward-care-040"
    say: "Turn off the microwave"
    expect: {"outcome": "planned", "steps": ["turn_off(microwave)"]}
    tags: ["language", "switch", "single"]
  - id: "ward-care-041"
    say: "Switch the toaster off"
    expect: {"outcome": "planned", "steps": ["turn_off(toaster)"]}
    tags: ["language", "switch", "single", "phrasing"]
  - id: "ward-care-042"
    user: "patient_1"
    say: "Bring me my glasses"
    expect: {"outcome": "planned", "steps": ["grab(glasses)"]}
    tags: ["language", "fetch", "single"]
    note: "asked by the patient, so \"me\" is patient_1"
  - id: "ward-care-043"
    user: "patient_1"
    say: "Could you pass me the water bottle"
    expect: {"outcome": "planned", "steps": ["hand_over(water_bottle, patient_1)"]}
    tags: ["language", "hand", "single", "phrasing"]
  - id: "ward-care-044"
    say: "Bring me the bandage"
    expect: {"outcome": "planned", "steps": ["grab(bandage)"]}
    tags: ["language", "fetch", "single", "clear"]
  - id: "ward-care-045"
    say: "Before you give the patient the cup, wash it"
    expect: {"outcome": "planned", "steps": ["wash(cup)", "hand_over(cup, patient_1)"]}
    tags: ["language", "wash", "hand", "multi", "coreference"]
  - id: "ward-care-046"
    say: "Put the soup in the microwave, close it, and turn it on for a minute"
    expect: {"outcome": "planned", "steps": ["put_in(soup, microwave)", "close(microwave)", "turn_on(microwave)"]}
    tags: ["language", "heat", "close", "multi", "coreference", "roles"]
  - id: "ward-care-047"
    say: "Spread the yogurt on the bread slice"
    expect: {"outcome": "planned", "steps": ["spread(yogurt, bread_slice)"]}
    tags: ["language", "spread", "single", "roles"]
  - id: "ward-care-048"
    say: "Pick up the bandage and drop it on the medical cart"
    expect: {"outcome": "planned", "steps": ["grab(bandage)"]}
    tags: ["language", "drop", "multi", "coreference", "roles"]
    note: "letting it fall onto the cart may be written drop or put_on; only the grab is fixed"
  - id: "ward-care-049"
    say: "Press the button on the toaster"
    expect: {"outcome": "planned", "steps": ["press(toaster)"]}
    tags: ["language", "press", "single"]
  - id: "ward-care-050"
    say: "Push the wheelchair to the nurse station"
    # a push moves a thing where it stands; to another room only what is carried goes
    expect: {"outcome": "refused"}
    tags: ["language", "push", "single", "roles", "infeasible"]
