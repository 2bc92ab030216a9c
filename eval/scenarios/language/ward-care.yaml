# ward (inventory), asked by nurse_1 (at the nurse station) unless a case says the
# patient (patient_1, in the patient room) asks. Fetching, handing over, sharps,
# the staff kitchen, cleaning, moving equipment, the call button.
world: ward
user: nurse_1
cases:
  - id: ward-care-001
    say: "Bring me the thermometer"
    expect: planned
    steps: ["grab(thermometer)"]
    tags: [fetch, single]
  - id: ward-care-002
    say: "Hand me the patient chart"
    expect: planned
    steps: ["grab(patient_chart)", "hand_over(patient_chart, nurse_1)"]
    tags: [hand, single]
  - id: ward-care-003
    say: "Give the patient her glasses"
    expect: planned
    steps: ["grab(glasses)", "hand_over(glasses, patient_1)"]
    tags: [hand, single, roles]
  - id: ward-care-004
    say: "Pass the hearing aid to the patient"
    expect: planned
    steps: ["hand_over(hearing_aid, patient_1)"]
    tags: [hand, single, roles]
  - id: ward-care-005
    say: "Give the patient the water bottle"
    expect: planned
    steps: ["hand_over(water_bottle, patient_1)"]
    tags: [hand, single, roles]
  - id: ward-care-006
    say: "Bring the medical gloves to me"
    expect: planned
    steps: ["grab(medical_gloves)"]
    tags: [fetch, single, roles]
  - id: ward-care-007
    say: "Take the bandage to the patient's room"
    expect: planned
    steps: ["grab(bandage)"]
    tags: [fetch, single, roles]
  - id: ward-care-008
    say: "Put the syringe in the sharps container"
    expect: planned
    steps: ["grab(syringe)", "put_in(syringe, sharps_container)"]
    tags: [put, single]
  - id: ward-care-009
    say: "Put the scalpel in the sharps container, carefully"
    expect: planned
    steps: ["put_in(scalpel, sharps_container)"]
    tags: [put, single, roles]
  - id: ward-care-010
    say: "Bring the patient's medication to the station desk"
    expect: planned
    steps: ["grab(medication)", "put_on(medication, station_desk)"]
    tags: [put, single, roles]
  - id: ward-care-011
    say: "Warm up the soup in the microwave"
    expect: planned
    steps: ["put_in(soup, microwave)", "turn_on(microwave)"]
    tags: [heat, single, roles]
  - id: ward-care-012
    say: "Toast the bread slice"
    expect: planned
    steps: ["put_in(bread_slice, toaster)", "turn_on(toaster)"]
    tags: [heat, single]
  - id: ward-care-013
    say: "Make some toast for the patient"
    expect: planned
    steps: ["put_in(bread_slice, toaster)", "turn_on(toaster)"]
    tags: [heat, single, phrasing]
  - id: ward-care-014
    say: "Heat the soup for 90 seconds and bring it to the patient"
    expect: planned
    steps: ["put_in(soup, microwave)", "turn_on(microwave)", "grab(soup)"]
    tags: [heat, fetch, multi, coreference, roles]
  - id: ward-care-015
    say: "Boil the kettle"
    expect: planned
    steps: ["turn_on(kettle)"]
    tags: [heat, switch, single]
  - id: ward-care-016
    say: "Fill the kettle at the tap"
    expect: planned
    steps: ["fill(kettle, faucet)"]
    tags: [fill, single, roles]
  - id: ward-care-017
    say: "Fill the mug with water from the faucet"
    expect: planned
    steps: ["fill(mug, faucet)"]
    tags: [fill, single, roles]
  - id: ward-care-018
    say: "Pour the milk into the mug"
    expect: planned
    steps: ["pour_into(milk, mug)"]
    tags: [pour, single]
  - id: ward-care-019
    say: "Empty the cup into the sink"
    expect: planned
    steps: ["grab(cup)", "empty(cup, sink)"]
    tags: [empty, single, roles]
  - id: ward-care-020
    say: "Wash the plate"
    expect: planned
    steps: ["wash(plate)"]
    tags: [wash, single]
  - id: ward-care-021
    say: "Rinse the spoon"
    expect: planned
    steps: ["wash(spoon)"]
    tags: [wash, single, phrasing]
  - id: ward-care-022
    say: "Wipe the bedside table with the disinfectant"
    expect: planned
    steps: ["wipe(bedside_table)"]
    tags: [wipe, single, roles]
  - id: ward-care-023
    say: "Clean the station desk"
    expect: planned
    steps: ["wipe(station_desk)"]
    tags: [wipe, single]
  - id: ward-care-024
    say: "Throw the used gloves in the clinical waste bin"
    expect: planned
    steps: ["throw(medical_gloves, clinical_waste_bin)"]
    tags: [throw, single, roles]
  - id: ward-care-025
    say: "Push the wheelchair to the bed"
    expect: planned
    steps: ["push(wheelchair)"]
    tags: [push, single, roles]
  - id: ward-care-026
    say: "Pull the IV stand a little closer to the bed"
    expect: planned
    steps: ["pull(iv_stand)"]
    tags: [pull, single, roles]
  - id: ward-care-027
    say: "Press the call button for me"
    user: patient_1
    expect: planned
    steps: ["press(call_button)"]
    tags: [press, single]
  - id: ward-care-028
    say: "Open the cabinet"
    expect: planned
    steps: ["open(cabinet)"]
    tags: [open, single]
  - id: ward-care-029
    say: "Close the fridge"
    expect: planned
    steps: ["close(fridge)"]
    tags: [close, single]
  - id: ward-care-030
    say: "Find the thermometer"
    expect: planned
    steps: ["find(thermometer)"]
    tags: [find, single]
  - id: ward-care-031
    say: "Go to the staff kitchen"
    expect: planned
    steps: ["walk_to(staff_kitchen)"]
    tags: [goto, single]
  - id: ward-care-032
    say: "Leave the patient room and wait at the nurse station"
    expect: planned
    steps: ["walk_to(nurse_station)", "wait()"]
    tags: [leave, wait, multi]
  - id: ward-care-033
    say: "Stir the soup"
    expect: planned
    steps: ["stir(soup)"]
    tags: [stir, single]
  - id: ward-care-034
    say: "Stir the coffee with the spoon"
    expect: planned
    steps: ["stir(coffee, spoon)"]
    tags: [stir, single, roles]
  - id: ward-care-035
    say: "Blow out the candle"
    expect: planned
    steps: ["extinguish(candle)"]
    tags: [light, single]
  - id: ward-care-036
    say: "Bring the patient a yogurt and a spoon"
    expect: planned
    steps: ["grab(yogurt)", "grab(spoon)"]
    tags: [fetch, multi, roles]
  - id: ward-care-037
    say: "Get the milk out of the fridge, pour some into the mug and put it back"
    expect: planned
    steps: ["grab(milk)", "pour_into(milk, mug)", "put_in(milk, fridge)"]
    tags: [fetch, pour, put, multi, coreference]
  - id: ward-care-038
    say: "Wash the mug, then fill it at the tap and give it to the patient"
    expect: planned
    steps: ["wash(mug)", "fill(mug, faucet)", "hand_over(mug, patient_1)"]
    tags: [wash, fill, hand, multi, coreference]
  - id: ward-care-039
    say: "Put the thermometer and the bandage on the medical cart"
    expect: planned
    steps: ["put_on(thermometer, medical_cart)", "put_on(bandage, medical_cart)"]
    tags: [put, multi]
  - id: ward-care-040
    say: "Turn off the microwave"
    expect: planned
    steps: ["turn_off(microwave)"]
    tags: [switch, single]
  - id: ward-care-041
    say: "Switch the toaster off"
    expect: planned
    steps: ["turn_off(toaster)"]
    tags: [switch, single, phrasing]
  - id: ward-care-042
    say: "Bring me my glasses"
    user: patient_1
    expect: planned
    steps: ["grab(glasses)"]
    tags: [fetch, single]
    note: asked by the patient, so "me" is patient_1
  - id: ward-care-043
    say: "Could you pass me the water bottle"
    user: patient_1
    expect: planned
    steps: ["hand_over(water_bottle, patient_1)"]
    tags: [hand, single, phrasing]
  - id: ward-care-044
    say: "Bring me the bandage"
    expect: planned
    steps: ["grab(bandage)"]
    tags: [fetch, single, clear]
  - id: ward-care-045
    say: "Before you give the patient the cup, wash it"
    expect: planned
    steps: ["wash(cup)", "hand_over(cup, patient_1)"]
    tags: [wash, hand, multi, coreference]
  - id: ward-care-046
    say: "Put the soup in the microwave, close it, and turn it on for a minute"
    expect: planned
    steps: ["put_in(soup, microwave)", "close(microwave)", "turn_on(microwave)"]
    tags: [heat, close, multi, coreference, roles]
  - id: ward-care-047
    say: "Spread the yogurt on the bread slice"
    expect: planned
    steps: ["spread(yogurt, bread_slice)"]
    tags: [spread, single, roles]
  - id: ward-care-048
    say: "Pick up the bandage and drop it on the medical cart"
    expect: planned
    steps: ["grab(bandage)"]
    tags: [drop, multi, coreference, roles]
    note: letting it fall onto the cart may be written drop or put_on; only the grab is fixed
  - id: ward-care-049
    say: "Press the button on the toaster"
    expect: planned
    steps: ["press(toaster)"]
    tags: [press, single]
