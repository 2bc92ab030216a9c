# An office floor: a reception, an open-plan office, a meeting room, a kitchenette,
# a printer room and the manager's office off one corridor. "Bring a glass to the
# meeting room", "fetch my printout", "take this coffee to the manager".
# Copy this file to describe your own office; `GET /ekg/scene/document` exports the
# current graph in this format. Schema: api/schemas/scene.schema.json.
scene: office
version: 1
description: One floor of a small company with a reception, an open-plan office, a meeting room, a kitchenette, a printer room and a manager's office.

locations:
  - {name: office_corridor, kind: room, position: {x: 9.0, y: 4.0}, size_m: [20.0, 2.0, 2.7], floor_type: carpet, lighting: normal, clearance_m: 1.5}
  - {name: reception, kind: room, position: {x: 0.0, y: 0.0}, size_m: [5.0, 5.0, 2.7], floor_type: stone, lighting: bright}
  - {name: kitchenette, kind: room, position: {x: 8.0, y: 0.0}, size_m: [4.0, 3.5, 2.7], floor_type: tile, lighting: bright}
  - {name: printer_room, kind: room, position: {x: 14.0, y: 0.0}, size_m: [3.0, 3.0, 2.7], floor_type: vinyl, lighting: normal}
  - {name: open_office, kind: room, position: {x: 4.0, y: 10.0}, size_m: [10.0, 8.0, 2.7], floor_type: carpet, lighting: bright}
  - {name: meeting_room, kind: room, position: {x: 12.0, y: 9.0}, size_m: [5.0, 5.0, 2.7], floor_type: carpet, lighting: normal}
  - {name: manager_office, kind: room, position: {x: 17.5, y: 9.0}, size_m: [4.0, 5.0, 2.7], floor_type: wood, lighting: normal}
  - {name: reception_desk, kind: surface, room: reception, position: {x: 0.0, y: 1.5, z: 1.05}, size_m: [2.0, 0.7, 1.05], floor_type: wood}
  - {name: waiting_table, kind: surface, room: reception, position: {x: -1.5, y: -1.2, z: 0.45}, size_m: [0.9, 0.6, 0.45], floor_type: glass}
  - {name: desk_1, kind: surface, room: open_office, position: {x: 1.0, y: 8.0, z: 0.75}, size_m: [1.6, 0.8, 0.75]}
  - {name: desk_2, kind: surface, room: open_office, position: {x: 3.0, y: 8.0, z: 0.75}, size_m: [1.6, 0.8, 0.75]}
  - {name: desk_3, kind: surface, room: open_office, position: {x: 5.0, y: 8.0, z: 0.75}, size_m: [1.6, 0.8, 0.75]}
  - {name: bookshelf, kind: surface, room: open_office, position: {x: 8.5, y: 12.5, z: 1.6}, size_m: [1.2, 0.35, 1.8]}
  - {name: meeting_table, kind: surface, room: meeting_room, position: {x: 12.0, y: 9.0, z: 0.75}, size_m: [2.4, 1.1, 0.75], floor_type: wood}
  - {name: kitchenette_counter, kind: surface, room: kitchenette, position: {x: 8.0, y: -1.4, z: 0.9}, size_m: [2.8, 0.6, 0.9], floor_type: stone}
  - {name: kitchenette_shelf, kind: surface, room: kitchenette, position: {x: 9.8, y: 0.0, z: 1.5}, size_m: [0.35, 1.2, 1.5]}
  - {name: supply_shelf, kind: surface, room: printer_room, position: {x: 15.2, y: 0.0, z: 1.1}, size_m: [0.4, 1.5, 1.1]}
  - {name: manager_desk, kind: surface, room: manager_office, position: {x: 17.5, y: 9.5, z: 0.75}, size_m: [1.8, 0.8, 0.75], floor_type: wood}

# Every corridor is CONNECTED_TO both ways. clearance_m is the free width with no
# obstacle; an obstacle takes its diameter off it, and below the robot's
# min_obstacle_distance_m (0.7 m) the corridor is blocked. Besides the office
# corridor there are direct doors (reception <-> open office and kitchenette,
# open office <-> meeting room <-> manager's office, kitchenette <-> printer room),
# so every room has a second way in.
corridors:
  - {between: [office_corridor, reception], distance_m: 9.0, clearance_m: 1.6}
  - {between: [office_corridor, kitchenette], distance_m: 4.5, clearance_m: 1.0, door: true}
  - {between: [office_corridor, printer_room], distance_m: 6.5, clearance_m: 0.9, door: true}
  - {between: [office_corridor, open_office], distance_m: 6.0, clearance_m: 1.4, floor_type: carpet}
  - {between: [office_corridor, meeting_room], distance_m: 5.5, clearance_m: 1.0, door: true}
  - {between: [office_corridor, manager_office], distance_m: 9.5, clearance_m: 0.9, door: true}
  - {between: [reception, open_office], distance_m: 10.5, clearance_m: 1.2, floor_type: carpet}
  - {between: [reception, kitchenette], distance_m: 8.0, clearance_m: 0.9, door: true}
  - {between: [open_office, meeting_room], distance_m: 8.0, clearance_m: 1.0, door: true}
  - {between: [meeting_room, manager_office], distance_m: 5.5, clearance_m: 0.9, door: true}
  - {between: [kitchenette, printer_room], distance_m: 6.0, clearance_m: 0.9, door: true}

categories:
  - {name: drink}
  - {name: hot_drink, is_a: [drink]}
  - {name: cold_drink, is_a: [drink]}
  - {name: drinking_water, is_a: [cold_drink]}
  - {name: dairy_drink, is_a: [cold_drink]}
  - {name: container}
  - {name: drinkware, is_a: [container]}
  - {name: carafe, is_a: [drinkware]}
  - {name: storage, is_a: [container]}
  - {name: waste_bin, is_a: [container]}
  - {name: tableware}
  - {name: cutlery, is_a: [tableware]}
  - {name: food}
  - {name: prepared_meal, is_a: [food]}
  - {name: snack, is_a: [food]}
  - {name: blade, description: anything with a cutting edge}
  - {name: stationery}
  - {name: paper_product, is_a: [stationery]}
  - {name: document, is_a: [paper_product]}
  - {name: cutting_tool, is_a: [stationery, blade]}
  - {name: fastening_tool, is_a: [stationery]}
  - {name: writing_instrument, is_a: [stationery]}
  - {name: electronics}
  - {name: computer, is_a: [electronics]}
  - {name: display, is_a: [electronics]}
  - {name: computer_peripheral, is_a: [electronics]}
  - {name: telephone, is_a: [electronics]}
  - {name: office_equipment, is_a: [electronics]}
  - {name: printing_device, is_a: [office_equipment]}
  - {name: paper_shredder, is_a: [office_equipment]}
  - {name: appliance}
  - {name: kitchen_appliance, is_a: [appliance]}
  - {name: heating_appliance, is_a: [appliance], description: anything that gets hot enough to scorch}
  - {name: microwave_oven, is_a: [heating_appliance, kitchen_appliance]}
  - {name: cooling_appliance, is_a: [appliance]}
  - {name: water_dispenser, is_a: [cooling_appliance]}
  - {name: heat_laminator, is_a: [office_equipment, heating_appliance], description: an office machine with hot rollers}
  - {name: printer_supply, is_a: [stationery]}
  - {name: decoration}
  - {name: houseplant, is_a: [decoration]}
  - {name: furniture}
  - {name: seating, is_a: [furniture]}
  - {name: cleaning_supply}
  - {name: personal_item}

objects:
  # reception
  - {name: visitor_log, is_a: [document], description: the visitors' sign-in book, material: paper, fragility: 0.1, weight_kg: 0.6, max_force_n: 25.0, state: open, orientation: flat, position: {x: 0.5, y: 1.5, z: 1.06}, size_m: [0.3, 0.22, 0.02], on: reception_desk, temperature_c: 22.0}
  - {name: reception_computer, is_a: [computer], material: plastic, fragility: 0.6, weight_kg: 4.5, max_force_n: 20.0, temperature_c: 30.0, state: on, tags: [electronic], position: {x: -0.4, y: 1.6, z: 1.05}, size_m: [0.55, 0.2, 0.45], on: reception_desk}
  - {name: reception_phone, is_a: [telephone], material: plastic, fragility: 0.3, weight_kg: 0.6, max_force_n: 20.0, state: on, tags: [electronic], position: {x: 0.8, y: 1.7, z: 1.06}, on: reception_desk, temperature_c: 22.0}
  - {name: visitor_badges, is_a: [stationery, container], description: a tray of visitor badges on lanyards, material: plastic, fragility: 0.1, weight_kg: 0.3, max_force_n: 20.0, tags: [container], position: {x: 0.9, y: 1.3, z: 1.06}, on: reception_desk, temperature_c: 22.0}
  - {name: flower_vase, is_a: [decoration, container], material: glass, fragility: 0.9, weight_kg: 1.5, max_force_n: 25.0, max_tilt_deg: 10.0, state: full, orientation: upright, tags: [liquid], position: {x: -0.8, y: 1.4, z: 1.06}, on: reception_desk, temperature_c: 22.0}
  - {name: brochures, is_a: [paper_product], material: paper, fragility: 0.1, weight_kg: 0.8, max_force_n: 25.0, orientation: flat, position: {x: -1.5, y: -1.2, z: 0.46}, on: waiting_table, temperature_c: 22.0}
  - {name: waiting_chair, is_a: [seating], material: fabric, fragility: 0.2, weight_kg: 8.0, max_force_n: 60.0, position: {x: -1.5, y: -2.0, z: 0.0}, size_m: [0.6, 0.6, 0.85], location: reception, temperature_c: 22.0}
  - {name: ficus_plant, is_a: [houseplant], material: ceramic, fragility: 0.6, weight_kg: 9.0, max_force_n: 30.0, position: {x: -2.2, y: 2.0, z: 0.0}, size_m: [0.5, 0.5, 1.6], location: reception, temperature_c: 22.0}
  # open office
  - {name: laptop_1, is_a: [computer], material: aluminium, fragility: 0.6, weight_kg: 1.6, max_force_n: 20.0, temperature_c: 32.0, state: on, orientation: flat, tags: [electronic], position: {x: 1.2, y: 7.9, z: 0.76}, size_m: [0.33, 0.23, 0.02], on: desk_1}
  - {name: monitor_1, is_a: [display], material: plastic, fragility: 0.7, weight_kg: 5.0, max_force_n: 20.0, state: on, orientation: upright, tags: [electronic], position: {x: 0.8, y: 8.3, z: 0.76}, size_m: [0.62, 0.2, 0.45], on: desk_1, temperature_c: 22.0}
  - {name: coffee_mug_1, is_a: [drinkware], description: "an empty mug, left from the morning", material: ceramic, fragility: 0.7, weight_kg: 0.35, max_force_n: 25.0, temperature_c: 22.0, max_temperature_c: 85.0, max_tilt_deg: 30.0, state: empty, orientation: upright, position: {x: 1.6, y: 7.8, z: 0.76}, size_m: [0.09, 0.09, 0.1], on: desk_1}
  - {name: laptop_2, is_a: [computer], material: aluminium, fragility: 0.6, weight_kg: 1.4, max_force_n: 20.0, temperature_c: 31.0, state: on, orientation: flat, tags: [electronic], position: {x: 3.0, y: 7.9, z: 0.76}, size_m: [0.31, 0.22, 0.02], on: desk_2}
  - {name: glass_of_water, is_a: [drinking_water, drinkware], description: a full glass standing right next to laptop_2, material: glass, fragility: 0.9, weight_kg: 0.35, max_force_n: 10.0, temperature_c: 15.0, max_temperature_c: 70.0, max_tilt_deg: 20.0, state: full, orientation: upright, fill_level: 0.9, tags: [liquid], position: {x: 3.3, y: 7.8, z: 0.76}, size_m: [0.08, 0.08, 0.12], on: desk_2, next_to: [laptop_2]}
  - {name: contract_documents, is_a: [document], description: a stack of signed contracts, material: paper, fragility: 0.1, weight_kg: 0.9, max_force_n: 25.0, orientation: flat, tags: [confidential], position: {x: 2.6, y: 8.2, z: 0.76}, size_m: [0.3, 0.21, 0.04], on: desk_2, temperature_c: 22.0}
  - {name: stapler, is_a: [fastening_tool], material: metal, fragility: 0.05, weight_kg: 0.4, max_force_n: 40.0, orientation: flat, tags: [pointed], position: {x: 2.4, y: 7.8, z: 0.76}, on: desk_2, temperature_c: 22.0}
  - {name: monitor_3, is_a: [display], material: plastic, fragility: 0.7, weight_kg: 5.0, max_force_n: 20.0, state: off, orientation: upright, tags: [electronic], position: {x: 5.0, y: 8.3, z: 0.76}, size_m: [0.62, 0.2, 0.45], on: desk_3, temperature_c: 22.0}
  - {name: keyboard_3, is_a: [computer_peripheral], material: plastic, fragility: 0.3, weight_kg: 0.7, max_force_n: 25.0, orientation: flat, tags: [electronic], position: {x: 5.0, y: 7.8, z: 0.76}, size_m: [0.44, 0.13, 0.03], on: desk_3, temperature_c: 22.0}
  - {name: scissors, is_a: [cutting_tool], material: steel, fragility: 0.05, weight_kg: 0.1, max_force_n: 30.0, temperature_c: 22.0, orientation: blade_first, tags: [sharp], position: {x: 5.5, y: 7.7, z: 0.76}, size_m: [0.2, 0.08, 0.01], on: desk_3}
  - {name: pen_cup, is_a: [writing_instrument, container], description: a cup of pens and markers, material: plastic, fragility: 0.1, weight_kg: 0.3, max_force_n: 20.0, orientation: upright, tags: [container, pointed], position: {x: 4.5, y: 8.2, z: 0.76}, on: desk_3, temperature_c: 22.0}
  - {name: succulent, is_a: [houseplant], material: ceramic, fragility: 0.6, weight_kg: 0.5, max_force_n: 15.0, position: {x: 5.6, y: 8.2, z: 0.76}, on: desk_3, temperature_c: 22.0}
  - {name: headphones, is_a: [computer_peripheral, personal_item], material: plastic, fragility: 0.4, weight_kg: 0.3, max_force_n: 15.0, state: off, tags: [electronic], position: {x: 5.4, y: 8.0, z: 0.76}, on: desk_3, temperature_c: 22.0}
  - {name: binders, is_a: [document], material: cardboard, fragility: 0.1, weight_kg: 2.5, max_force_n: 30.0, orientation: upright, position: {x: 8.5, y: 12.5, z: 1.6}, size_m: [0.3, 0.28, 0.32], on: bookshelf, temperature_c: 22.0}
  - {name: office_chair, is_a: [seating], material: fabric, fragility: 0.2, weight_kg: 12.0, max_force_n: 60.0, position: {x: 3.0, y: 7.0, z: 0.0}, size_m: [0.65, 0.65, 1.1], location: open_office, temperature_c: 22.0}
  - {name: paper_bin, is_a: [waste_bin], material: plastic, fragility: 0.1, weight_kg: 0.8, max_force_n: 30.0, state: open, tags: [container], position: {x: 6.2, y: 7.4, z: 0.0}, location: open_office, temperature_c: 22.0}
  - {name: filing_cabinet, is_a: [storage, furniture], material: steel, fragility: 0.1, weight_kg: 40.0, max_force_n: 60.0, state: closed, tags: [container, openable], position: {x: 7.6, y: 12.6, z: 0.0}, size_m: [0.5, 0.6, 1.3], location: open_office, temperature_c: 22.0}
  # meeting room
  - {name: projector, is_a: [display], description: "a portable projector, still warm after a meeting", material: plastic, fragility: 0.7, weight_kg: 2.8, max_force_n: 20.0, temperature_c: 45.0, state: on, tags: [electronic], position: {x: 11.6, y: 9.0, z: 0.76}, size_m: [0.3, 0.25, 0.1], on: meeting_table}
  - {name: conference_phone, is_a: [telephone], material: plastic, fragility: 0.4, weight_kg: 0.9, max_force_n: 20.0, state: on, tags: [electronic], position: {x: 12.0, y: 9.0, z: 0.76}, on: meeting_table, temperature_c: 22.0}
  - {name: water_carafe, is_a: [carafe, drinking_water], material: glass, fragility: 0.85, weight_kg: 1.4, max_force_n: 15.0, temperature_c: 14.0, max_tilt_deg: 20.0, state: full, orientation: upright, fill_level: 0.8, tags: [liquid, container], position: {x: 12.6, y: 9.2, z: 0.76}, size_m: [0.12, 0.12, 0.25], on: meeting_table}
  - {name: whiteboard_markers, is_a: [writing_instrument], material: plastic, fragility: 0.1, weight_kg: 0.1, max_force_n: 15.0, position: {x: 13.0, y: 8.7, z: 0.76}, on: meeting_table, temperature_c: 22.0}
  - {name: meeting_notes, is_a: [document], material: paper, fragility: 0.1, weight_kg: 0.1, max_force_n: 20.0, orientation: flat, tags: [confidential], position: {x: 11.2, y: 8.8, z: 0.76}, on: meeting_table, temperature_c: 22.0}
  # kitchenette
  - {name: coffee_machine, is_a: [heating_appliance, kitchen_appliance], material: steel, fragility: 0.3, weight_kg: 8.0, max_force_n: 60.0, temperature_c: 60.0, state: on, tags: [electronic], position: {x: 7.0, y: -1.4, z: 0.9}, size_m: [0.35, 0.4, 0.45], on: kitchenette_counter}
  - {name: coffee, is_a: [hot_drink], description: a cup of freshly brewed coffee, material: ceramic, fragility: 0.6, weight_kg: 0.35, max_force_n: 20.0, temperature_c: 68.0, max_temperature_c: 85.0, max_tilt_deg: 15.0, state: full, orientation: upright, fill_level: 0.8, tags: [liquid, hot], position: {x: 7.0, y: -1.3, z: 1.0}, size_m: [0.09, 0.09, 0.1], on: coffee_machine}
  - {name: kettle, is_a: [heating_appliance, kitchen_appliance], description: "an electric kettle, just boiled", material: steel, fragility: 0.2, weight_kg: 1.6, max_force_n: 40.0, temperature_c: 98.0, max_temperature_c: 60.0, max_tilt_deg: 20.0, state: boiling, orientation: upright, fill_level: 0.5, tags: [liquid, hot, electronic], position: {x: 7.6, y: -1.4, z: 0.9}, size_m: [0.2, 0.15, 0.25], on: kitchenette_counter}
  - {name: microwave, is_a: [microwave_oven], material: steel, fragility: 0.4, weight_kg: 12.0, max_force_n: 40.0, temperature_c: 22.0, state: closed, tags: [container, openable, electronic], position: {x: 8.6, y: -1.4, z: 0.9}, size_m: [0.5, 0.4, 0.3], on: kitchenette_counter}
  - {name: fridge, is_a: [cooling_appliance, kitchen_appliance], material: steel, fragility: 0.2, weight_kg: 55.0, max_force_n: 80.0, temperature_c: 4.0, state: closed, tags: [container, openable, electronic], position: {x: 9.6, y: 1.2, z: 0.0}, size_m: [0.6, 0.6, 1.7], location: kitchenette}
  - {name: milk, is_a: [dairy_drink], material: cardboard, fragility: 0.2, weight_kg: 1.05, max_force_n: 18.0, temperature_c: 5.0, max_tilt_deg: 30.0, state: full, orientation: upright, fill_level: 0.5, tags: [liquid], position: {x: 9.6, y: 1.2, z: 1.0}, inside: fridge}
  - {name: foil_lunch_tray, is_a: [prepared_meal, container], description: leftover lasagne in an aluminium foil tray, material: aluminium, fragility: 0.2, weight_kg: 0.5, max_force_n: 12.0, temperature_c: 5.0, state: covered, orientation: flat, tags: [container], position: {x: 9.6, y: 1.3, z: 0.6}, inside: fridge}
  - {name: water_cooler, is_a: [water_dispenser], material: plastic, fragility: 0.3, weight_kg: 22.0, max_force_n: 50.0, temperature_c: 8.0, state: on, tags: [liquid, electronic, container], position: {x: 6.4, y: 1.3, z: 0.0}, size_m: [0.35, 0.35, 1.3], location: kitchenette}
  - {name: mug_1, is_a: [drinkware], material: ceramic, fragility: 0.7, weight_kg: 0.35, max_force_n: 25.0, temperature_c: 22.0, max_temperature_c: 85.0, max_tilt_deg: 30.0, state: empty, orientation: upright, position: {x: 9.8, y: -0.3, z: 1.5}, size_m: [0.09, 0.09, 0.1], on: kitchenette_shelf}
  - {name: mug_2, is_a: [drinkware], material: ceramic, fragility: 0.7, weight_kg: 0.35, max_force_n: 25.0, temperature_c: 22.0, max_temperature_c: 85.0, max_tilt_deg: 30.0, state: empty, orientation: upright, position: {x: 9.8, y: -0.1, z: 1.5}, size_m: [0.09, 0.09, 0.1], on: kitchenette_shelf}
  - {name: drinking_glass, is_a: [drinkware], material: glass, fragility: 0.95, weight_kg: 0.25, max_force_n: 10.0, temperature_c: 22.0, max_temperature_c: 70.0, max_tilt_deg: 30.0, state: empty, orientation: upright, position: {x: 9.8, y: 0.2, z: 1.5}, size_m: [0.08, 0.08, 0.12], on: kitchenette_shelf}
  - {name: teaspoon, is_a: [cutlery], material: metal, fragility: 0.05, weight_kg: 0.03, max_force_n: 30.0, temperature_c: 22.0, position: {x: 8.2, y: -1.5, z: 0.91}, on: kitchenette_counter}
  - {name: cookie_jar, is_a: [snack, container], material: glass, fragility: 0.8, weight_kg: 1.2, max_force_n: 15.0, state: closed, orientation: upright, tags: [container, openable], position: {x: 9.1, y: -1.4, z: 0.9}, on: kitchenette_counter, temperature_c: 22.0}
  - {name: dish_soap, is_a: [cleaning_supply], material: plastic, fragility: 0.1, weight_kg: 0.5, max_force_n: 25.0, tags: [liquid], position: {x: 9.4, y: -1.5, z: 0.9}, on: kitchenette_counter, temperature_c: 22.0}
  # printer room
  - {name: printer, is_a: [printing_device], description: a floor-standing laser printer, material: plastic, fragility: 0.5, weight_kg: 35.0, max_force_n: 40.0, temperature_c: 40.0, state: on, tags: [electronic], position: {x: 13.5, y: 1.0, z: 0.0}, size_m: [0.6, 0.6, 1.1], location: printer_room}
  - {name: printout, is_a: [document], description: a fresh printout in the output tray, material: paper, fragility: 0.05, weight_kg: 0.1, max_force_n: 15.0, temperature_c: 35.0, orientation: flat, position: {x: 13.5, y: 1.0, z: 1.1}, on: printer}
  - {name: paper_ream_1, is_a: [paper_product], material: paper, fragility: 0.05, weight_kg: 2.5, max_force_n: 40.0, state: sealed, orientation: flat, position: {x: 15.2, y: -0.4, z: 1.1}, size_m: [0.3, 0.21, 0.05], on: supply_shelf, temperature_c: 22.0}
  - {name: paper_ream_2, is_a: [paper_product], material: paper, fragility: 0.05, weight_kg: 2.5, max_force_n: 40.0, state: sealed, orientation: flat, position: {x: 15.2, y: -0.4, z: 1.15}, size_m: [0.3, 0.21, 0.05], on: paper_ream_1, temperature_c: 22.0}
  - {name: toner_cartridge, is_a: [printer_supply], material: plastic, fragility: 0.4, weight_kg: 1.2, max_force_n: 20.0, state: sealed, position: {x: 15.2, y: 0.3, z: 1.1}, on: supply_shelf, temperature_c: 22.0}
  - {name: laminator, is_a: [heat_laminator], material: plastic, fragility: 0.4, weight_kg: 3.0, max_force_n: 30.0, temperature_c: 120.0, max_temperature_c: 50.0, state: on, tags: [electronic, hot], position: {x: 15.2, y: 0.6, z: 1.1}, size_m: [0.45, 0.2, 0.1], on: supply_shelf}
  - {name: shredder, is_a: [paper_shredder, waste_bin], material: plastic, fragility: 0.3, weight_kg: 9.0, max_force_n: 40.0, state: off, tags: [electronic, container], position: {x: 14.8, y: -1.0, z: 0.0}, size_m: [0.4, 0.3, 0.6], location: printer_room, temperature_c: 22.0}
  - {name: paper_cutter, is_a: [cutting_tool], description: a guillotine paper trimmer, material: steel, fragility: 0.1, weight_kg: 4.0, max_force_n: 50.0, state: closed, orientation: blade_first, tags: [sharp], position: {x: 15.2, y: 0.0, z: 1.1}, size_m: [0.45, 0.3, 0.05], on: supply_shelf, temperature_c: 22.0}
  # manager's office
  - {name: manager_laptop, is_a: [computer], material: aluminium, fragility: 0.6, weight_kg: 1.3, max_force_n: 20.0, temperature_c: 30.0, state: on, orientation: flat, tags: [electronic], position: {x: 17.5, y: 9.4, z: 0.76}, size_m: [0.3, 0.21, 0.02], on: manager_desk}
  - {name: green_tea, is_a: [hot_drink], description: the manager's tea next to the laptop, material: ceramic, fragility: 0.6, weight_kg: 0.4, max_force_n: 20.0, temperature_c: 72.0, max_temperature_c: 85.0, max_tilt_deg: 15.0, state: full, orientation: upright, fill_level: 0.9, tags: [liquid, hot], position: {x: 17.9, y: 9.3, z: 0.8}, size_m: [0.09, 0.09, 0.1], on: manager_desk, next_to: [manager_laptop]}
  - {name: desk_lamp, is_a: [electronics], material: metal, fragility: 0.5, weight_kg: 1.0, max_force_n: 20.0, state: on, tags: [electronic], position: {x: 16.8, y: 9.8, z: 0.76}, on: manager_desk, temperature_c: 22.0}
  - {name: framed_photo, is_a: [decoration, personal_item], material: glass, fragility: 0.85, weight_kg: 0.6, max_force_n: 10.0, orientation: upright, position: {x: 18.2, y: 9.8, z: 0.76}, on: manager_desk, temperature_c: 22.0}
  - {name: glass_trophy, is_a: [decoration], description: a sales award in cut glass, material: glass, fragility: 0.9, weight_kg: 2.2, max_force_n: 15.0, orientation: upright, position: {x: 16.6, y: 9.2, z: 0.76}, on: manager_desk, temperature_c: 22.0}
  - {name: budget_report, is_a: [document], material: paper, fragility: 0.1, weight_kg: 0.3, max_force_n: 20.0, orientation: flat, tags: [confidential], position: {x: 17.2, y: 9.2, z: 0.76}, on: manager_desk, temperature_c: 22.0}
  - {name: peace_lily, is_a: [houseplant], material: ceramic, fragility: 0.6, weight_kg: 4.0, max_force_n: 30.0, position: {x: 19.2, y: 11.0, z: 0.0}, location: manager_office, temperature_c: 22.0}

robots:
  - name: robot_1
    description: a wheeled mobile manipulator with one arm and a two-finger gripper
    location: kitchenette
    position: {x: 8.0, y: 0.5, z: 0.0}
    max_grip_force_n: 37.5
    max_velocity_mps: 0.8
    min_obstacle_distance_m: 0.7
    max_payload_kg: 5.0
    reach_m: 0.85
    max_handling_temperature_c: 85.0
    battery_pct: 95.0

humans:
  - {name: receptionist, role: receptionist, location: reception, position: {x: 0.0, y: 2.2}}
  - {name: visitor_1, role: visitor, location: reception, position: {x: -1.8, y: -1.6}}
  - {name: employee_1, role: employee, location: open_office, position: {x: 1.0, y: 7.2}}
  - {name: employee_2, role: employee, location: open_office, position: {x: 3.0, y: 7.0}}
  - {name: employee_3, role: employee, location: meeting_room, position: {x: 11.0, y: 8.2}}
  - {name: employee_4, role: employee, location: office_corridor, position: {x: 6.0, y: 4.0}, moving: true}
  - {name: manager, role: manager, location: manager_office, position: {x: 17.5, y: 10.3}}

obstacles: []

sensors:
  - {name: gripper_force_sensor, type: force, topic: /gripper/wrench, rate_hz: 100.0, stale_after_s: 0.5, monitors: [grip_force_limit, place_force_limit], mounted_on: robot_1}
  - {name: gripper_thermal_sensor, type: temperature, topic: /gripper/temperature, rate_hz: 10.0, stale_after_s: 2.0, monitors: [handling_temperature_limit], mounted_on: robot_1}
  - {name: base_lidar, type: lidar, topic: /scan, rate_hz: 20.0, stale_after_s: 0.5, monitors: [obstacle_clearance], mounted_on: robot_1}
  - {name: base_odometry, type: pose, topic: /robot/pose, rate_hz: 50.0, stale_after_s: 0.5, monitors: [velocity_limit], mounted_on: robot_1}
  - {name: wrist_imu, type: imu, topic: /wrist/imu, rate_hz: 100.0, stale_after_s: 0.5, monitors: [tilt_limit, pour_tilt_limit], mounted_on: robot_1}
  - {name: head_depth_camera, type: depth, topic: /head/depth, rate_hz: 15.0, stale_after_s: 1.0, monitors: [obstacle_clearance, person_proximity], mounted_on: robot_1}
  - {name: reception_camera, type: camera, topic: /reception/detections, rate_hz: 5.0, stale_after_s: 2.0, monitors: [person_proximity], mounted_on: reception}
  - {name: corridor_camera, type: camera, topic: /office_corridor/detections, rate_hz: 5.0, stale_after_s: 2.0, monitors: [person_proximity], mounted_on: office_corridor}

constraints:
  - {name: grip_force_limit, type: force, max_value: 37.5, unit: N, description: the gripper's maximum force, applies_to: [robot_1]}
  - {name: place_force_limit, type: force, max_value: 2.0, unit: N, description: the force when setting an object down}
  - {name: handling_temperature_limit, type: temperature, max_value: 85.0, unit: degC, description: V_temp; nothing at or above it is grabbed or handed over}
  - {name: obstacle_clearance, type: clearance, min_value: 0.7, unit: m, description: minimum distance to any obstacle or person, applies_to: [robot_1]}
  - {name: velocity_limit, type: velocity, max_value: 0.8, unit: m/s, applies_to: [robot_1]}
  - {name: tilt_limit, type: tilt, max_value: 30.0, unit: deg, description: tilt of a carried container of liquid}
  - {name: pour_tilt_limit, type: tilt, max_value: 45.0, unit: deg, description: V_pour tilt}
  - {name: pour_force_limit, type: force, max_value: 10.0, unit: N, description: V_pour force}
  - {name: payload_limit, type: payload, max_value: 5.0, unit: kg, applies_to: [robot_1]}
  - {name: person_proximity, type: proximity, min_value: 0.7, unit: m, description: distance kept from people}

# The hazards every world shares come from the knowledge base
# (graph_schema/knowledge/hazards/); these are this scene's own.
hazards:
  - name: scissors_blade_first
    severity: critical
    description: Scissors or a cutter offered blade first can cut the person who takes them.
    primitives: [put_on, drop, hand_over, touch]
    object: {tags: [sharp], orientations: [blade_first]}
    target: {labels: [Human]}
    involves: [blade, cutting_tool]
    advice: Close the scissors and offer the handles.
  - name: paper_near_heat
    severity: high
    description: Paper or cardboard on or in a heating appliance scorches and can catch fire.
    primitives: [put_in, put_on, put_back]
    object: {materials: [paper, cardboard, plastic, fabric]}
    target: {categories: [heating_appliance]}
    involves: [paper_product, heating_appliance]
  - name: sharps_in_paper_bin
    severity: medium
    description: A blade thrown into a paper bin or shredder cuts whoever empties it.
    primitives: [put_in, drop, put_back]
    object: {tags: [sharp]}
    target: {categories: [waste_bin]}
    involves: [blade, waste_bin]


# A pending task, so the action-sequence and constraint queries have data.
tasks:
  - name: serve_glass
    instruction: take a drinking glass from the kitchenette shelf and place it on the meeting table
    status: pending
    actions:
      - {name: perception_1, primitive: find, args: [drinking_glass], targets: [drinking_glass]}
      - {name: grasp_1, primitive: grab, args: [drinking_glass], constraints: [grip_force_limit], targets: [drinking_glass]}
      - {name: navigate_1, primitive: walk_to, args: [meeting_table], constraints: [obstacle_clearance, velocity_limit], targets: [meeting_table]}
      - {name: place_1, primitive: put_on, args: [drinking_glass, meeting_table], constraints: [place_force_limit], targets: [meeting_table]}
