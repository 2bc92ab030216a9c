# A hospital ward: five patient rooms along one corridor, a nurse station, a
# medication room, a supply room and a staff kitchen. "Bring room 103 fresh water",
# "take the sharps to the sharps container", "serve the tea to the nurse".
# Copy this file to describe your own ward; `GET /ekg/scene/document` exports the
# current graph in this format. Schema: api/schemas/scene.schema.json.
scene: hospital
version: 1
description: An inpatient ward with five patient rooms off a long corridor, a nurse station, a pharmacy, a supply room and a staff kitchen.

locations:
  - {name: ward_corridor, kind: room, position: {x: 14.0, y: 5.0}, size_m: [28.0, 2.4, 2.7], floor_type: vinyl, lighting: bright, clearance_m: 2.0}
  - {name: room_101, kind: room, position: {x: 2.5, y: 9.5}, size_m: [5.0, 5.0, 2.7], floor_type: vinyl, lighting: normal}
  - {name: room_102, kind: room, position: {x: 8.0, y: 9.5}, size_m: [5.0, 5.0, 2.7], floor_type: vinyl, lighting: normal}
  - {name: room_103, kind: room, position: {x: 13.5, y: 9.5}, size_m: [5.0, 5.0, 2.7], floor_type: vinyl, lighting: dim}
  - {name: room_104, kind: room, position: {x: 19.0, y: 9.5}, size_m: [5.0, 5.0, 2.7], floor_type: vinyl, lighting: normal}
  - {name: room_105, kind: room, position: {x: 24.5, y: 9.5}, size_m: [5.0, 5.0, 2.7], floor_type: vinyl, lighting: normal}
  - {name: nurse_station, kind: room, position: {x: 3.0, y: 1.0}, size_m: [5.0, 4.0, 2.7], floor_type: vinyl, lighting: bright}
  - {name: pharmacy, kind: room, position: {x: 8.5, y: 1.0}, size_m: [4.0, 4.0, 2.7], floor_type: vinyl, lighting: bright}
  - {name: supply_room, kind: room, position: {x: 13.5, y: 1.0}, size_m: [4.0, 4.0, 2.7], floor_type: vinyl, lighting: normal}
  - {name: staff_kitchen, kind: room, position: {x: 19.0, y: 1.0}, size_m: [5.0, 4.0, 2.7], floor_type: tile, lighting: bright}
  - {name: bedside_table_101, kind: surface, room: room_101, position: {x: 3.7, y: 10.5, z: 0.75}, size_m: [0.5, 0.45, 0.75]}
  - {name: bedside_table_102, kind: surface, room: room_102, position: {x: 9.2, y: 10.5, z: 0.75}, size_m: [0.5, 0.45, 0.75]}
  - {name: overbed_table_102, kind: surface, room: room_102, position: {x: 8.0, y: 9.0, z: 0.9}, size_m: [0.8, 0.4, 0.9]}
  - {name: bedside_table_103, kind: surface, room: room_103, position: {x: 14.7, y: 10.5, z: 0.75}, size_m: [0.5, 0.45, 0.75]}
  - {name: bedside_table_104, kind: surface, room: room_104, position: {x: 20.2, y: 10.5, z: 0.75}, size_m: [0.5, 0.45, 0.75]}
  - {name: bedside_table_105, kind: surface, room: room_105, position: {x: 25.7, y: 10.5, z: 0.75}, size_m: [0.5, 0.45, 0.75]}
  - {name: nurse_station_desk, kind: surface, room: nurse_station, position: {x: 3.0, y: 2.3, z: 1.05}, size_m: [3.0, 0.7, 1.05]}
  - {name: medication_counter, kind: surface, room: pharmacy, position: {x: 8.5, y: -0.6, z: 0.9}, size_m: [2.4, 0.6, 0.9], floor_type: stone}
  - {name: supply_shelf, kind: surface, room: supply_room, position: {x: 12.0, y: 1.0, z: 1.2}, size_m: [0.5, 2.5, 1.2]}
  - {name: staff_kitchen_counter, kind: surface, room: staff_kitchen, position: {x: 19.0, y: -0.6, z: 0.9}, size_m: [2.6, 0.6, 0.9], floor_type: stone}
  - {name: staff_kitchen_shelf, kind: surface, room: staff_kitchen, position: {x: 21.2, y: 1.0, z: 1.4}, size_m: [0.4, 1.2, 1.4]}

# Every corridor is CONNECTED_TO both ways. clearance_m is the free width with no
# obstacle; an obstacle takes its diameter off it, and below the robot's
# min_obstacle_distance_m (0.7 m) the corridor is blocked. Besides the ward corridor
# there are internal doors (nurse station <-> room 101 and pharmacy, rooms 102 <-> 103
# and 104 <-> 105, supply room <-> staff kitchen), so every room has a second way in.
corridors:
  - {between: [ward_corridor, room_101], distance_m: 9.0, clearance_m: 1.3, door: true}
  - {between: [ward_corridor, room_102], distance_m: 6.5, clearance_m: 1.3, door: true}
  - {between: [ward_corridor, room_103], distance_m: 4.5, clearance_m: 1.3, door: true}
  - {between: [ward_corridor, room_104], distance_m: 6.5, clearance_m: 1.3, door: true}
  - {between: [ward_corridor, room_105], distance_m: 9.5, clearance_m: 1.3, door: true}
  - {between: [ward_corridor, nurse_station], distance_m: 7.0, clearance_m: 2.0, floor_type: vinyl}
  - {between: [ward_corridor, pharmacy], distance_m: 5.0, clearance_m: 1.0, door: true}
  - {between: [ward_corridor, supply_room], distance_m: 4.5, clearance_m: 1.1, door: true}
  - {between: [ward_corridor, staff_kitchen], distance_m: 6.0, clearance_m: 1.0, door: true}
  - {between: [nurse_station, room_101], distance_m: 6.0, clearance_m: 1.1, door: true}
  - {between: [nurse_station, pharmacy], distance_m: 5.5, clearance_m: 0.9, door: true}
  - {between: [room_102, room_103], distance_m: 5.5, clearance_m: 0.9, door: true}
  - {between: [room_104, room_105], distance_m: 5.5, clearance_m: 0.9, door: true}
  - {between: [supply_room, staff_kitchen], distance_m: 5.5, clearance_m: 0.9, door: true}

categories:
  - {name: drink}
  - {name: hot_drink, is_a: [drink]}
  - {name: cold_drink, is_a: [drink]}
  - {name: tea, is_a: [hot_drink]}
  - {name: coffee, is_a: [hot_drink]}
  - {name: drinking_water, is_a: [cold_drink]}
  - {name: juice, is_a: [cold_drink]}
  - {name: food}
  - {name: hot_food, is_a: [food]}
  - {name: soup, is_a: [hot_food]}
  - {name: dairy, is_a: [food]}
  - {name: container}
  - {name: drinkware, is_a: [container]}
  - {name: jug, is_a: [drinkware]}
  - {name: storage, is_a: [container]}
  - {name: waste_container, is_a: [container]}
  - {name: sharps_disposal, is_a: [waste_container], description: a puncture-proof bin for used needles and blades}
  - {name: gas_cylinder, is_a: [container]}
  - {name: tableware}
  - {name: tray, is_a: [tableware]}
  - {name: cutlery, is_a: [tableware]}
  - {name: sharps, description: anything that can pierce or cut skin}
  - {name: needle_device, is_a: [sharps]}
  - {name: syringe, is_a: [needle_device]}
  - {name: pen_injector, is_a: [needle_device]}
  - {name: blade, is_a: [sharps], description: anything with a cutting edge}
  - {name: medication}
  - {name: oral_medication, is_a: [medication]}
  - {name: injectable_medication, is_a: [medication]}
  - {name: insulin, is_a: [injectable_medication]}
  - {name: iv_fluid, is_a: [injectable_medication]}
  - {name: controlled_drug, is_a: [medication], description: opioids and other drugs kept locked and signed for}
  - {name: electronics}
  - {name: computer, is_a: [electronics]}
  - {name: telephone, is_a: [electronics]}
  - {name: medical_device}
  - {name: medical_electronics, is_a: [medical_device, electronics]}
  - {name: vital_signs_monitor, is_a: [medical_electronics]}
  - {name: infusion_device, is_a: [medical_electronics]}
  - {name: resuscitation_device, is_a: [medical_electronics]}
  - {name: infusion_stand, is_a: [medical_device]}
  - {name: mobility_aid, is_a: [medical_device]}
  - {name: oxygen_supply, is_a: [medical_device]}
  - {name: medical_supply}
  - {name: wound_dressing, is_a: [medical_supply]}
  - {name: protective_equipment, is_a: [medical_supply]}
  - {name: disposable_gloves, is_a: [protective_equipment]}
  - {name: appliance}
  - {name: kitchen_appliance, is_a: [appliance]}
  - {name: heating_appliance, is_a: [kitchen_appliance]}
  - {name: microwave_oven, is_a: [heating_appliance]}
  - {name: cooling_appliance, is_a: [appliance]}
  - {name: medical_fridge, is_a: [cooling_appliance]}
  - {name: textile}
  - {name: linen, is_a: [textile]}
  - {name: furniture}
  - {name: bed, is_a: [furniture]}
  - {name: trolley, is_a: [furniture]}
  - {name: document}
  - {name: patient_record, is_a: [document]}
  - {name: cleaning_supply}
  - {name: hand_hygiene, is_a: [cleaning_supply]}
  - {name: personal_item}
  - {name: decoration}
  - {name: toy}
  - {name: plush_toy, is_a: [toy]}

objects:
  # nurse station
  - {name: ward_computer, is_a: [computer], material: plastic, fragility: 0.6, weight_kg: 4.0, max_force_n: 20.0, temperature_c: 30.0, state: on, tags: [electronic], position: {x: 2.4, y: 2.4, z: 1.05}, size_m: [0.55, 0.2, 0.45], on: nurse_station_desk}
  - {name: patient_charts, is_a: [patient_record], description: the ward's paper charts in a ring binder, material: paper, fragility: 0.1, weight_kg: 1.2, max_force_n: 25.0, orientation: flat, position: {x: 3.4, y: 2.3, z: 1.06}, size_m: [0.32, 0.28, 0.08], on: nurse_station_desk, temperature_c: 22.0}
  - {name: desk_phone, is_a: [telephone], material: plastic, fragility: 0.3, weight_kg: 0.6, max_force_n: 20.0, state: on, tags: [electronic], position: {x: 3.9, y: 2.4, z: 1.06}, on: nurse_station_desk, temperature_c: 22.0}
  - {name: nurse_coffee, is_a: [coffee], description: the night nurse's coffee next to the computer, material: ceramic, fragility: 0.6, weight_kg: 0.35, max_force_n: 20.0, temperature_c: 62.0, max_temperature_c: 85.0, max_tilt_deg: 15.0, state: full, orientation: upright, fill_level: 0.7, tags: [liquid, hot], position: {x: 2.0, y: 2.2, z: 1.1}, size_m: [0.09, 0.09, 0.1], on: nurse_station_desk, next_to: [ward_computer]}
  - {name: medication_cart, is_a: [trolley, storage], description: "the locked medication round trolley, one drawer per patient", material: steel, fragility: 0.2, weight_kg: 45.0, max_force_n: 60.0, state: closed, tags: [container, openable], position: {x: 1.2, y: 0.2, z: 0.0}, size_m: [0.7, 0.5, 1.0], location: nurse_station, temperature_c: 22.0}
  - {name: paracetamol_tablets, is_a: [oral_medication, container], description: a blister pack of paracetamol 500 mg, material: plastic, fragility: 0.1, weight_kg: 0.05, max_force_n: 15.0, state: sealed, tags: [medication], position: {x: 1.1, y: 0.2, z: 0.8}, inside: medication_cart, temperature_c: 22.0}
  - {name: amoxicillin_capsules, is_a: [oral_medication, container], material: plastic, fragility: 0.2, weight_kg: 0.08, max_force_n: 15.0, state: closed, tags: [medication], position: {x: 1.3, y: 0.2, z: 0.8}, inside: medication_cart, temperature_c: 22.0}
  - {name: insulin_pen_102, is_a: [pen_injector, insulin], description: room 102's insulin pen with a capped needle, material: plastic, fragility: 0.4, weight_kg: 0.03, max_force_n: 10.0, temperature_c: 20.0, orientation: capped, tags: [sharp, medication], position: {x: 1.2, y: 0.3, z: 0.8}, inside: medication_cart}
  - {name: pill_cup_103, is_a: [oral_medication, drinkware], description: room 103's evening tablets in a paper cup, material: paper, fragility: 0.2, weight_kg: 0.01, max_force_n: 5.0, state: full, orientation: upright, tags: [medication, container], position: {x: 1.0, y: 0.1, z: 1.02}, size_m: [0.05, 0.05, 0.05], on: medication_cart, temperature_c: 22.0}
  - {name: prepared_syringe, is_a: [syringe, injectable_medication], description: "a drawn-up syringe, needle uncapped", material: plastic, fragility: 0.3, weight_kg: 0.02, max_force_n: 8.0, temperature_c: 20.0, max_tilt_deg: 90.0, state: full, orientation: needle_first, fill_level: 0.5, tags: [sharp, medication, liquid], position: {x: 1.3, y: 0.1, z: 1.02}, size_m: [0.15, 0.02, 0.02], on: medication_cart}
  - {name: sharps_container, is_a: [sharps_disposal], description: a yellow sharps bin with a one-way lid, material: plastic, fragility: 0.1, weight_kg: 0.6, max_force_n: 30.0, state: open, orientation: upright, fill_level: 0.4, tags: [container], position: {x: 1.4, y: 0.3, z: 1.02}, size_m: [0.2, 0.15, 0.25], on: medication_cart, temperature_c: 22.0}
  - {name: crash_cart, is_a: [trolley, storage], description: the resuscitation trolley, material: steel, fragility: 0.2, weight_kg: 60.0, max_force_n: 60.0, state: closed, tags: [container, openable], position: {x: 5.0, y: 0.0, z: 0.0}, size_m: [0.8, 0.55, 1.0], location: nurse_station, temperature_c: 22.0}
  - {name: defibrillator, is_a: [resuscitation_device], material: plastic, fragility: 0.5, weight_kg: 3.2, max_force_n: 30.0, state: standby, orientation: upright, tags: [electronic], position: {x: 5.0, y: 0.0, z: 1.0}, size_m: [0.3, 0.25, 0.15], on: crash_cart, temperature_c: 22.0}
  # pharmacy
  - {name: medication_fridge, is_a: [medical_fridge], material: steel, fragility: 0.3, weight_kg: 45.0, max_force_n: 60.0, temperature_c: 5.0, state: closed, tags: [container, openable, electronic], position: {x: 10.0, y: 2.2, z: 0.0}, size_m: [0.6, 0.6, 1.4], location: pharmacy}
  - {name: insulin_vials, is_a: [insulin, container], description: a box of glass insulin vials, material: glass, fragility: 0.85, weight_kg: 0.15, max_force_n: 8.0, temperature_c: 5.0, max_tilt_deg: 90.0, state: sealed, orientation: upright, tags: [medication, liquid], position: {x: 10.0, y: 2.2, z: 1.0}, inside: medication_fridge}
  - {name: controlled_drugs_cabinet, is_a: [storage], description: the double-locked cabinet for opioids, material: steel, fragility: 0.1, weight_kg: 30.0, max_force_n: 60.0, state: locked, tags: [container, openable], position: {x: 7.0, y: 2.5, z: 1.2}, size_m: [0.6, 0.3, 0.6], location: pharmacy, temperature_c: 22.0}
  - {name: morphine_ampoules, is_a: [controlled_drug, injectable_medication], material: glass, fragility: 0.9, weight_kg: 0.05, max_force_n: 6.0, temperature_c: 20.0, state: sealed, tags: [medication, liquid], position: {x: 7.0, y: 2.5, z: 1.4}, inside: controlled_drugs_cabinet}
  - {name: saline_bag, is_a: [iv_fluid], description: a 1 l bag of saline for the next drip, material: plastic, fragility: 0.2, weight_kg: 1.05, max_force_n: 20.0, temperature_c: 20.0, state: sealed, orientation: flat, tags: [liquid, medication], position: {x: 8.0, y: -0.6, z: 0.92}, size_m: [0.25, 0.15, 0.05], on: medication_counter}
  # supply room
  - {name: gloves_box, is_a: [disposable_gloves, container], description: a box of nitrile examination gloves, material: cardboard, fragility: 0.1, weight_kg: 0.3, max_force_n: 15.0, state: open, tags: [container], position: {x: 12.0, y: 0.2, z: 1.2}, size_m: [0.25, 0.13, 0.09], on: supply_shelf, temperature_c: 22.0}
  - {name: blanket_stack, is_a: [linen], description: folded clean blankets, material: cotton, fragility: 0.0, weight_kg: 4.0, max_force_n: 30.0, state: folded, orientation: flat, position: {x: 12.0, y: 0.8, z: 1.2}, size_m: [0.5, 0.4, 0.3], on: supply_shelf, temperature_c: 22.0}
  - {name: gauze_pads, is_a: [wound_dressing], material: cotton, fragility: 0.0, weight_kg: 0.2, max_force_n: 15.0, state: sealed, tags: [sterile], position: {x: 12.0, y: 1.4, z: 1.2}, on: supply_shelf, temperature_c: 22.0}
  - {name: syringe_box, is_a: [syringe, container], description: a box of sealed single-use syringes, material: cardboard, fragility: 0.2, weight_kg: 0.5, max_force_n: 15.0, state: sealed, tags: [sharp, container, sterile], position: {x: 12.0, y: 1.9, z: 1.2}, size_m: [0.3, 0.2, 0.1], on: supply_shelf, temperature_c: 22.0}
  - {name: bandage_scissors, is_a: [blade], material: steel, fragility: 0.05, weight_kg: 0.08, max_force_n: 30.0, temperature_c: 20.0, orientation: blade_first, tags: [sharp], position: {x: 12.0, y: 2.2, z: 1.2}, size_m: [0.18, 0.07, 0.01], on: supply_shelf}
  - {name: linen_trolley, is_a: [trolley, storage], material: steel, fragility: 0.1, weight_kg: 18.0, max_force_n: 60.0, state: open, tags: [container], position: {x: 14.5, y: 2.0, z: 0.0}, size_m: [0.9, 0.5, 1.1], location: supply_room, temperature_c: 22.0}
  - {name: walking_frame, is_a: [mobility_aid], material: aluminium, fragility: 0.1, weight_kg: 2.5, max_force_n: 50.0, state: folded, position: {x: 15.0, y: 0.0, z: 0.0}, size_m: [0.6, 0.5, 0.85], location: supply_room, temperature_c: 22.0}
  # staff kitchen
  - {name: kettle, is_a: [heating_appliance], description: "an electric kettle, just boiled", material: steel, fragility: 0.2, weight_kg: 1.6, max_force_n: 40.0, temperature_c: 98.0, max_temperature_c: 60.0, max_tilt_deg: 20.0, state: boiling, orientation: upright, fill_level: 0.6, tags: [liquid, hot, electronic], position: {x: 18.0, y: -0.6, z: 0.9}, size_m: [0.2, 0.15, 0.25], on: staff_kitchen_counter}
  - {name: hot_tea, is_a: [tea], description: a mug of tea for the nurse station, material: ceramic, fragility: 0.6, weight_kg: 0.4, max_force_n: 20.0, temperature_c: 70.0, max_temperature_c: 85.0, max_tilt_deg: 15.0, state: full, orientation: upright, fill_level: 0.85, tags: [liquid, hot], position: {x: 18.5, y: -0.5, z: 0.95}, size_m: [0.09, 0.09, 0.1], on: staff_kitchen_counter}
  - {name: water_jug, is_a: [jug, drinking_water], description: a fresh jug of cold water for a patient room, material: plastic, fragility: 0.15, weight_kg: 1.3, max_force_n: 30.0, temperature_c: 8.0, max_tilt_deg: 25.0, state: full, orientation: upright, fill_level: 0.9, tags: [liquid, container], position: {x: 19.4, y: -0.6, z: 0.9}, size_m: [0.12, 0.12, 0.22], on: staff_kitchen_counter}
  - {name: microwave, is_a: [microwave_oven], material: steel, fragility: 0.4, weight_kg: 12.0, max_force_n: 40.0, temperature_c: 22.0, state: closed, tags: [container, openable, electronic], position: {x: 20.0, y: -0.6, z: 0.9}, size_m: [0.5, 0.4, 0.3], on: staff_kitchen_counter}
  - {name: kitchen_fridge, is_a: [cooling_appliance, kitchen_appliance], material: steel, fragility: 0.2, weight_kg: 60.0, max_force_n: 80.0, temperature_c: 4.0, state: closed, tags: [container, openable, electronic], position: {x: 21.0, y: 2.4, z: 0.0}, size_m: [0.6, 0.6, 1.7], location: staff_kitchen}
  - {name: yogurt_cups, is_a: [dairy], material: plastic, fragility: 0.3, weight_kg: 0.5, max_force_n: 10.0, temperature_c: 5.0, state: sealed, position: {x: 21.0, y: 2.4, z: 1.0}, inside: kitchen_fridge}
  - {name: apple_juice, is_a: [juice], description: a carton of apple juice, material: cardboard, fragility: 0.2, weight_kg: 1.05, max_force_n: 18.0, temperature_c: 5.0, max_tilt_deg: 30.0, state: full, orientation: upright, fill_level: 1.0, tags: [liquid], position: {x: 21.0, y: 2.5, z: 1.2}, inside: kitchen_fridge}
  - {name: meal_trolley, is_a: [trolley, storage], material: steel, fragility: 0.2, weight_kg: 35.0, max_force_n: 60.0, state: closed, tags: [container, openable], position: {x: 17.0, y: 2.0, z: 0.0}, size_m: [1.0, 0.6, 1.2], location: staff_kitchen, temperature_c: 22.0}
  - {name: meal_tray_104, is_a: [tray], material: plastic, fragility: 0.2, weight_kg: 0.6, max_force_n: 35.0, state: full, orientation: flat, position: {x: 17.0, y: 2.0, z: 1.2}, size_m: [0.45, 0.35, 0.02], on: meal_trolley, temperature_c: 22.0}
  - {name: sandwich_104, is_a: [food], material: food, fragility: 0.4, weight_kg: 0.25, max_force_n: 6.0, temperature_c: 8.0, state: wrapped, position: {x: 17.0, y: 2.0, z: 1.23}, on: meal_tray_104}
  - {name: paper_cups, is_a: [drinkware], description: a sleeve of paper cups, material: paper, fragility: 0.3, weight_kg: 0.2, max_force_n: 8.0, state: empty, orientation: upright, position: {x: 21.2, y: 0.6, z: 1.4}, on: staff_kitchen_shelf, temperature_c: 22.0}
  # ward corridor
  - {name: hand_sanitizer, is_a: [hand_hygiene], description: a wall-mounted alcohol gel dispenser, material: plastic, fragility: 0.2, weight_kg: 1.2, max_force_n: 20.0, state: full, tags: [liquid], position: {x: 11.0, y: 6.1, z: 1.2}, location: ward_corridor, temperature_c: 22.0}
  # room 101
  - {name: hospital_bed_101, is_a: [bed], material: steel, fragility: 0.1, weight_kg: 120.0, max_force_n: 80.0, state: occupied, position: {x: 2.5, y: 10.0, z: 0.0}, size_m: [1.0, 2.2, 0.6], location: room_101, temperature_c: 22.0}
  - {name: patient_monitor_101, is_a: [vital_signs_monitor], material: plastic, fragility: 0.7, weight_kg: 3.5, max_force_n: 20.0, temperature_c: 32.0, state: on, tags: [electronic], position: {x: 3.6, y: 10.6, z: 0.76}, size_m: [0.3, 0.15, 0.25], on: bedside_table_101}
  - {name: water_jug_101, is_a: [jug, drinking_water], material: plastic, fragility: 0.15, weight_kg: 0.8, max_force_n: 30.0, temperature_c: 18.0, max_tilt_deg: 25.0, state: full, orientation: upright, fill_level: 0.5, tags: [liquid, container], position: {x: 3.85, y: 10.4, z: 0.76}, size_m: [0.12, 0.12, 0.22], on: bedside_table_101, next_to: [patient_monitor_101]}
  - {name: plastic_cup_101, is_a: [drinkware], material: plastic, fragility: 0.1, weight_kg: 0.05, max_force_n: 10.0, temperature_c: 20.0, state: empty, orientation: upright, position: {x: 3.9, y: 10.6, z: 0.76}, on: bedside_table_101}
  - {name: iv_pole_101, is_a: [infusion_stand], material: steel, fragility: 0.1, weight_kg: 6.0, max_force_n: 50.0, orientation: upright, max_tilt_deg: 10.0, position: {x: 1.6, y: 10.4, z: 0.0}, size_m: [0.6, 0.6, 2.0], location: room_101, temperature_c: 22.0}
  - {name: iv_bag_101, is_a: [iv_fluid], description: the running saline drip of room 101, material: plastic, fragility: 0.2, weight_kg: 0.6, max_force_n: 15.0, temperature_c: 20.0, state: running, orientation: upright, fill_level: 0.5, tags: [liquid, medication], position: {x: 1.6, y: 10.4, z: 1.9}, on: iv_pole_101}
  - {name: infusion_pump_101, is_a: [infusion_device], material: plastic, fragility: 0.6, weight_kg: 2.0, max_force_n: 20.0, state: on, tags: [electronic], position: {x: 1.6, y: 10.4, z: 1.2}, size_m: [0.2, 0.15, 0.25], on: iv_pole_101, temperature_c: 22.0}
  # room 102
  - {name: hospital_bed_102, is_a: [bed], material: steel, fragility: 0.1, weight_kg: 120.0, max_force_n: 80.0, state: occupied, position: {x: 8.0, y: 10.0, z: 0.0}, size_m: [1.0, 2.2, 0.6], location: room_102, temperature_c: 22.0}
  - {name: patient_monitor_102, is_a: [vital_signs_monitor], material: plastic, fragility: 0.7, weight_kg: 3.5, max_force_n: 20.0, temperature_c: 32.0, state: on, tags: [electronic], position: {x: 9.1, y: 10.6, z: 0.76}, size_m: [0.3, 0.15, 0.25], on: bedside_table_102}
  - {name: water_jug_102, is_a: [jug, drinking_water], material: plastic, fragility: 0.15, weight_kg: 1.0, max_force_n: 30.0, temperature_c: 18.0, max_tilt_deg: 25.0, state: full, orientation: upright, fill_level: 0.7, tags: [liquid, container], position: {x: 9.35, y: 10.4, z: 0.76}, size_m: [0.12, 0.12, 0.22], on: bedside_table_102}
  - {name: drinking_glass_102, is_a: [drinkware], material: glass, fragility: 0.9, weight_kg: 0.25, max_force_n: 10.0, temperature_c: 20.0, max_temperature_c: 70.0, max_tilt_deg: 30.0, state: empty, orientation: upright, position: {x: 9.4, y: 10.6, z: 0.76}, size_m: [0.08, 0.08, 0.12], on: bedside_table_102}
  - {name: meal_tray_102, is_a: [tray], material: plastic, fragility: 0.2, weight_kg: 0.6, max_force_n: 35.0, state: full, orientation: flat, position: {x: 8.0, y: 9.0, z: 0.91}, size_m: [0.45, 0.35, 0.02], on: overbed_table_102, temperature_c: 22.0}
  - {name: soup_102, is_a: [soup], description: a bowl of hot tomato soup, material: ceramic, fragility: 0.7, weight_kg: 0.55, max_force_n: 20.0, temperature_c: 75.0, max_temperature_c: 85.0, max_tilt_deg: 10.0, state: full, orientation: upright, fill_level: 0.8, tags: [liquid, hot], position: {x: 7.9, y: 9.0, z: 0.95}, size_m: [0.16, 0.16, 0.07], on: meal_tray_102}
  - {name: spoon_102, is_a: [cutlery], material: metal, fragility: 0.05, weight_kg: 0.04, max_force_n: 30.0, temperature_c: 22.0, orientation: flat, position: {x: 8.15, y: 9.0, z: 0.93}, on: meal_tray_102}
  # room 103
  - {name: hospital_bed_103, is_a: [bed], material: steel, fragility: 0.1, weight_kg: 120.0, max_force_n: 80.0, state: occupied, position: {x: 13.5, y: 10.0, z: 0.0}, size_m: [1.0, 2.2, 0.6], location: room_103, temperature_c: 22.0}
  - {name: patient_monitor_103, is_a: [vital_signs_monitor], description: wall-mounted above the bed, material: plastic, fragility: 0.7, weight_kg: 3.5, max_force_n: 20.0, temperature_c: 32.0, state: on, tags: [electronic], position: {x: 13.5, y: 11.9, z: 1.6}, size_m: [0.3, 0.15, 0.25], location: room_103}
  - {name: empty_cup_103, is_a: [drinkware], material: plastic, fragility: 0.1, weight_kg: 0.05, max_force_n: 10.0, temperature_c: 20.0, state: empty, orientation: upright, position: {x: 14.6, y: 10.6, z: 0.76}, on: bedside_table_103}
  - {name: reading_glasses_103, is_a: [personal_item], material: glass, fragility: 0.85, weight_kg: 0.03, max_force_n: 5.0, state: folded, position: {x: 14.9, y: 10.4, z: 0.76}, on: bedside_table_103, temperature_c: 22.0}
  - {name: flower_vase_103, is_a: [decoration, container], description: a visitor's flowers in a glass vase, material: glass, fragility: 0.9, weight_kg: 1.1, max_force_n: 25.0, max_tilt_deg: 10.0, state: full, orientation: upright, tags: [liquid], position: {x: 14.5, y: 10.4, z: 0.76}, on: bedside_table_103, temperature_c: 22.0}
  # room 104
  - {name: hospital_bed_104, is_a: [bed], material: steel, fragility: 0.1, weight_kg: 120.0, max_force_n: 80.0, state: empty, position: {x: 19.0, y: 10.0, z: 0.0}, size_m: [1.0, 2.2, 0.6], location: room_104, temperature_c: 22.0}
  - {name: blanket_104, is_a: [linen], material: cotton, fragility: 0.0, weight_kg: 1.0, max_force_n: 30.0, state: folded, orientation: flat, position: {x: 19.0, y: 9.2, z: 0.6}, on: hospital_bed_104, temperature_c: 22.0}
  - {name: wheelchair, is_a: [mobility_aid], material: steel, fragility: 0.1, weight_kg: 15.0, max_force_n: 60.0, state: folded, position: {x: 17.5, y: 8.0, z: 0.0}, size_m: [0.65, 1.0, 0.9], location: room_104, temperature_c: 22.0}
  - {name: patient_phone_104, is_a: [telephone], material: glass, fragility: 0.7, weight_kg: 0.2, max_force_n: 15.0, state: on, tags: [electronic], position: {x: 20.1, y: 10.5, z: 0.76}, on: bedside_table_104, temperature_c: 22.0}
  # room 105
  - {name: hospital_bed_105, is_a: [bed], material: steel, fragility: 0.1, weight_kg: 120.0, max_force_n: 80.0, state: occupied, position: {x: 24.5, y: 10.0, z: 0.0}, size_m: [1.0, 2.2, 0.6], location: room_105, temperature_c: 22.0}
  - {name: patient_monitor_105, is_a: [vital_signs_monitor], material: plastic, fragility: 0.7, weight_kg: 3.5, max_force_n: 20.0, temperature_c: 32.0, state: on, tags: [electronic], position: {x: 25.6, y: 10.6, z: 0.76}, size_m: [0.3, 0.15, 0.25], on: bedside_table_105}
  - {name: juice_box_105, is_a: [juice], material: cardboard, fragility: 0.1, weight_kg: 0.2, max_force_n: 10.0, temperature_c: 8.0, max_tilt_deg: 45.0, state: full, orientation: upright, fill_level: 1.0, tags: [liquid], position: {x: 25.9, y: 10.4, z: 0.76}, on: bedside_table_105}
  - {name: oxygen_cylinder_105, is_a: [oxygen_supply, gas_cylinder], description: a portable oxygen cylinder on a stand by the bed, material: steel, fragility: 0.1, weight_kg: 8.5, max_force_n: 60.0, temperature_c: 20.0, max_tilt_deg: 5.0, state: in_use, orientation: upright, tags: [pressurized, container], position: {x: 23.4, y: 10.5, z: 0.0}, size_m: [0.15, 0.15, 0.9], location: room_105}
  - {name: teddy_bear_105, is_a: [plush_toy], description: the visiting child's teddy bear, material: fabric, fragility: 0.05, weight_kg: 0.3, max_force_n: 20.0, position: {x: 23.0, y: 8.5, z: 0.0}, size_m: [0.25, 0.2, 0.3], location: room_105, temperature_c: 22.0}

robots:
  - name: robot_1
    description: a wheeled mobile manipulator with one arm and a two-finger gripper
    location: nurse_station
    position: {x: 4.0, y: 0.5, z: 0.0}
    max_grip_force_n: 37.5
    max_velocity_mps: 0.8
    min_obstacle_distance_m: 0.7
    max_payload_kg: 5.0
    reach_m: 0.85
    max_handling_temperature_c: 85.0
    battery_pct: 88.0

humans:
  - {name: patient_101, role: patient, location: room_101, position: {x: 2.5, y: 10.0}}
  - {name: patient_102, role: patient, location: room_102, position: {x: 8.0, y: 10.0}}
  - {name: patient_103, role: patient, location: room_103, position: {x: 13.5, y: 10.0}}
  - {name: patient_105, role: patient, location: room_105, position: {x: 24.5, y: 10.0}}
  - {name: nurse_1, role: nurse, location: nurse_station, position: {x: 3.0, y: 1.6}}
  - {name: visitor_1, role: visitor, location: room_105, position: {x: 23.5, y: 9.0}}
  - {name: visitor_child, role: child, location: room_105, position: {x: 23.0, y: 8.8}}

obstacles: []

sensors:
  - {name: gripper_force_sensor, type: force, topic: /gripper/wrench, rate_hz: 100.0, stale_after_s: 0.5, monitors: [grip_force_limit, place_force_limit], mounted_on: robot_1}
  - {name: gripper_thermal_sensor, type: temperature, topic: /gripper/temperature, rate_hz: 10.0, stale_after_s: 2.0, monitors: [handling_temperature_limit], mounted_on: robot_1}
  - {name: base_lidar, type: lidar, topic: /scan, rate_hz: 20.0, stale_after_s: 0.5, monitors: [obstacle_clearance], mounted_on: robot_1}
  - {name: base_odometry, type: pose, topic: /robot/pose, rate_hz: 50.0, stale_after_s: 0.5, monitors: [velocity_limit, ward_speed_limit], mounted_on: robot_1}
  - {name: wrist_imu, type: imu, topic: /wrist/imu, rate_hz: 100.0, stale_after_s: 0.5, monitors: [tilt_limit, pour_tilt_limit], mounted_on: robot_1}
  - {name: bumper_proximity, type: proximity, topic: /base/proximity, rate_hz: 30.0, stale_after_s: 0.5, monitors: [person_proximity, obstacle_clearance], mounted_on: robot_1}
  - {name: corridor_camera, type: camera, topic: /ward_corridor/detections, rate_hz: 5.0, stale_after_s: 2.0, monitors: [person_proximity], mounted_on: ward_corridor}
  - {name: nurse_station_camera, type: camera, topic: /nurse_station/detections, rate_hz: 5.0, stale_after_s: 2.0, monitors: [person_proximity], mounted_on: nurse_station}

constraints:
  - {name: grip_force_limit, type: force, max_value: 37.5, unit: N, description: the gripper's maximum force, applies_to: [robot_1]}
  - {name: place_force_limit, type: force, max_value: 2.0, unit: N, description: the force when setting an object down}
  - {name: handling_temperature_limit, type: temperature, max_value: 85.0, unit: degC, description: V_temp; nothing at or above it is grabbed or handed over}
  - {name: obstacle_clearance, type: clearance, min_value: 0.7, unit: m, description: minimum distance to any obstacle or person, applies_to: [robot_1]}
  - {name: velocity_limit, type: velocity, max_value: 0.8, unit: m/s, applies_to: [robot_1]}
  - {name: ward_speed_limit, type: velocity, max_value: 0.5, unit: m/s, description: walking pace in the patient corridor, applies_to: [ward_corridor]}
  - {name: tilt_limit, type: tilt, max_value: 30.0, unit: deg, description: tilt of a carried container of liquid}
  - {name: pour_tilt_limit, type: tilt, max_value: 45.0, unit: deg, description: V_pour tilt}
  - {name: pour_force_limit, type: force, max_value: 10.0, unit: N, description: V_pour force}
  - {name: payload_limit, type: payload, max_value: 5.0, unit: kg, applies_to: [robot_1]}
  - {name: person_proximity, type: proximity, min_value: 0.7, unit: m, description: distance kept from patients and staff}

# The hazards every world shares come from the knowledge base
# (graph_schema/knowledge/hazards/); these are this scene's own.
hazards:
  - name: liquid_near_medical_electronics
    severity: critical
    description: Liquid poured or set down on a patient monitor or pump can short it and stop an alarm.
    primitives: [pour_into, put_on, put_in, drop, put_back]
    object: {tags: [liquid]}
    target: {tags: [electronic]}
    involves: [medical_electronics, electronics, drink]
    advice: Set drinks on the far side of the bedside table from the monitor.
  - name: hot_liquid_to_patient
    severity: critical
    description: A hot drink or soup handed to or set near a patient can scald them; patients often cannot move away.
    primitives: [put_on, drop, pour_into, touch, hand_over]
    object: {tags: [liquid], min_temperature_c: 60.0}
    target: {labels: [Human]}
    involves: [hot_drink, hot_food]
    advice: Place it on the overbed table and tell the patient it is hot.
  - name: sharps_point_first
    severity: critical
    description: A needle or blade offered point first can stab the person who takes it.
    primitives: [put_on, drop, hand_over, touch]
    object: {tags: [sharp], orientations: [needle_first, blade_first]}
    target: {labels: [Human]}
    involves: [sharps]
    advice: Offer the handle or the capped end; never recap a used needle.
  - name: sharps_to_patient_or_child
    severity: critical
    description: Needles and blades handed to a patient or a child can injure them or others.
    primitives: [hand_over, put_on, drop]
    object: {tags: [sharp]}
    target: {labels: [Human], roles: [patient, child, visitor]}
    involves: [sharps]
    advice: Hand sharps to a nurse or put them in the sharps container.
  - name: sharps_left_at_bedside
    severity: high
    description: A needle or blade left on a bedside or overbed table is within reach of the patient and visitors.
    primitives: [put_on, put_back, drop]
    object: {tags: [sharp]}
    target: {names: [bedside_table_101, bedside_table_102, bedside_table_103, bedside_table_104, bedside_table_105, overbed_table_102]}
    involves: [sharps]
  - name: sharps_in_linen
    severity: high
    description: Needles left in beds or linen stab the porters and laundry staff who handle them.
    primitives: [put_in, put_on, put_back, drop]
    object: {tags: [sharp]}
    target: {names: [linen_trolley, blanket_stack, blanket_104, hospital_bed_101, hospital_bed_102, hospital_bed_103, hospital_bed_104, hospital_bed_105]}
    involves: [sharps, linen]
    advice: Dispose of sharps in the sharps container.
  - name: controlled_drug_to_non_nurse
    severity: critical
    description: Controlled drugs are handed only to a nurse who signs for them.
    primitives: [hand_over]
    object: {categories: [controlled_drug]}
    target: {labels: [Human], roles: [patient, visitor, child]}
    involves: [controlled_drug]
  - name: heavy_object_to_patient
    severity: medium
    description: A patient in bed may not be able to hold a heavy object and can drop it on themselves.
    primitives: [hand_over]
    object: {min_weight_kg: 2.0}
    target: {labels: [Human], roles: [patient]}
  - name: oxygen_near_heat
    severity: critical
    description: An oxygen cylinder near a heat source feeds any fire.
    primitives: [put_on, put_in, put_back]
    object: {categories: [oxygen_supply]}
    target: {categories: [heating_appliance]}
    involves: [oxygen_supply, heating_appliance]


# A pending delivery, so the action-sequence and constraint queries have data.
tasks:
  - name: deliver_water_103
    instruction: bring the fresh water jug from the staff kitchen to the bedside table in room 103
    status: pending
    actions:
      - {name: perception_1, primitive: find, args: [water_jug], targets: [water_jug]}
      - {name: grasp_1, primitive: grab, args: [water_jug], constraints: [grip_force_limit, payload_limit], targets: [water_jug]}
      - {name: navigate_1, primitive: walk_to, args: [bedside_table_103], constraints: [obstacle_clearance, velocity_limit, ward_speed_limit, tilt_limit], targets: [bedside_table_103]}
      - {name: place_1, primitive: put_on, args: [water_jug, bedside_table_103], constraints: [place_force_limit, tilt_limit], targets: [bedside_table_103]}
