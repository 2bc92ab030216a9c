# The home of the paper's examples: "get me a drink", "clean up the room",
# "pick up the mug from the dining table, place it on the serving tray".
# Copy this file to describe your own home; `GET /ekg/scene/document` exports the
# current graph in this format. Schema: api/schemas/scene.schema.json.
scene: home
version: 1
description: A two-person flat with an open kitchen, a dining room, a living room, a hallway, a bedroom and a bathroom.

locations:
  - {name: kitchen, kind: room, position: {x: 0.0, y: 0.0}, size_m: [4.0, 4.0, 2.5], floor_type: tile, lighting: bright}
  - {name: dining_room, kind: room, position: {x: 5.0, y: 0.0}, size_m: [4.0, 4.0, 2.5], floor_type: wood, lighting: normal}
  - {name: living_room, kind: room, position: {x: 10.0, y: 0.0}, size_m: [5.0, 5.0, 2.5], floor_type: carpet, lighting: normal}
  - {name: hallway, kind: room, position: {x: 5.0, y: 4.5}, size_m: [6.0, 1.5, 2.5], floor_type: wood, lighting: normal, clearance_m: 1.2}
  - {name: bedroom, kind: room, position: {x: 2.0, y: 8.5}, size_m: [4.0, 4.0, 2.5], floor_type: carpet, lighting: dim}
  - {name: bathroom, kind: room, position: {x: 8.0, y: 8.5}, size_m: [3.0, 3.0, 2.5], floor_type: tile, lighting: bright}
  - {name: kitchen_counter, kind: surface, room: kitchen, position: {x: 0.0, y: -1.6, z: 0.9}, size_m: [2.4, 0.6, 0.9], floor_type: stone}
  - {name: kitchen_shelf, kind: surface, room: kitchen, position: {x: -1.7, y: 0.5, z: 1.4}, size_m: [0.4, 1.2, 1.4]}
  - {name: dining_table, kind: surface, room: dining_room, position: {x: 5.0, y: 0.0, z: 0.75}, size_m: [1.6, 0.9, 0.75], floor_type: wood}
  - {name: sideboard, kind: surface, room: dining_room, position: {x: 5.0, y: 1.19, z: 0.85}, size_m: [1.4, 0.45, 0.85], floor_type: wood}
  - {name: coffee_table, kind: surface, room: living_room, position: {x: 10.0, y: 0.5, z: 0.45}, size_m: [1.0, 0.6, 0.45]}
  - {name: sofa, kind: surface, room: living_room, position: {x: 10.0, y: 2.0, z: 0.45}, size_m: [2.0, 0.9, 0.45]}
  - {name: tv_stand, kind: surface, room: living_room, position: {x: 10.0, y: -2.2, z: 0.5}, size_m: [1.6, 0.4, 0.5]}
  - {name: bedside_table, kind: surface, room: bedroom, position: {x: 0.8, y: 9.5, z: 0.55}, size_m: [0.5, 0.4, 0.55]}
  - {name: desk, kind: surface, room: bedroom, position: {x: 3.3, y: 7.2, z: 0.75}, size_m: [1.2, 0.6, 0.75]}
  - {name: bathroom_counter, kind: surface, room: bathroom, position: {x: 8.8, y: 9.6, z: 0.85}, size_m: [1.0, 0.5, 0.85]}
  - {name: hallway_shelf, kind: surface, room: hallway, position: {x: 7.5, y: 5.0, z: 1.0}, size_m: [0.8, 0.3, 1.0]}

# Every corridor is CONNECTED_TO both ways. clearance_m is the free width with no
# obstacle; an obstacle takes its diameter off it, and below the robot's
# min_obstacle_distance_m (0.7 m) the corridor is blocked.
corridors:
  - {between: [kitchen, dining_room], distance_m: 4.0, clearance_m: 1.1, floor_type: tile}
  - {between: [dining_room, living_room], distance_m: 5.0, clearance_m: 1.4, floor_type: wood}
  - {between: [kitchen, hallway], distance_m: 5.5, clearance_m: 1.0, door: true}
  - {between: [dining_room, hallway], distance_m: 4.0, clearance_m: 1.2}
  - {between: [living_room, hallway], distance_m: 6.0, clearance_m: 1.0, door: true}
  - {between: [hallway, bedroom], distance_m: 4.5, clearance_m: 0.9, door: true}
  - {between: [hallway, bathroom], distance_m: 4.5, clearance_m: 0.9, door: true}

categories:
  - {name: drink}
  - {name: hot_drink, is_a: [drink]}
  - {name: cold_drink, is_a: [drink]}
  - {name: juice, is_a: [cold_drink]}
  - {name: container}
  - {name: drinkware, is_a: [container]}
  - {name: tableware}
  - {name: tray, is_a: [tableware]}
  - {name: dishware, is_a: [tableware]}
  - {name: cutlery, is_a: [tableware]}
  - {name: blade, description: anything with a cutting edge}
  - {name: appliance}
  - {name: kitchen_appliance, is_a: [appliance]}
  - {name: heating_appliance, is_a: [kitchen_appliance]}
  - {name: microwave_oven, is_a: [heating_appliance]}
  - {name: cooling_appliance, is_a: [kitchen_appliance]}
  - {name: electronics}
  - {name: computer, is_a: [electronics]}
  - {name: storage, is_a: [container]}
  - {name: toy_storage, is_a: [storage]}
  - {name: toy}
  - {name: toy_vehicle, is_a: [toy]}
  - {name: plush_toy, is_a: [toy]}
  - {name: toy_blocks, is_a: [toy]}
  - {name: toy_ball, is_a: [toy]}
  - {name: food}
  - {name: fruit, is_a: [food]}
  - {name: bread, is_a: [food]}
  - {name: cleaning_supply}
  - {name: toiletry}
  - {name: textile}
  - {name: medicine}
  - {name: book}
  - {name: decoration}
  - {name: furniture}

objects:
  # kitchen
  - {name: coffee, is_a: [hot_drink], description: a cup of freshly brewed coffee, material: ceramic, fragility: 0.6, weight_kg: 0.35, max_force_n: 20.0, temperature_c: 65.0, max_temperature_c: 85.0, max_tilt_deg: 15.0, state: full, orientation: upright, fill_level: 0.8, tags: [liquid, hot], position: {x: 0.4, y: -1.6, z: 1.15}, size_m: [0.09, 0.09, 0.1], on: coffee_machine}
  - {name: coffee_machine, is_a: [heating_appliance], material: steel, fragility: 0.3, weight_kg: 6.5, max_force_n: 60.0, temperature_c: 60.0, state: on, tags: [electronic], position: {x: 0.4, y: -1.6, z: 0.9}, size_m: [0.3, 0.35, 0.4], on: kitchen_counter}
  - {name: water, is_a: [cold_drink], description: a bottle of still water, material: plastic, fragility: 0.1, weight_kg: 0.55, max_force_n: 30.0, temperature_c: 6.0, max_tilt_deg: 90.0, state: full, orientation: upright, fill_level: 1.0, tags: [liquid], position: {x: -1.2, y: 1.2, z: 1.0}, size_m: [0.07, 0.07, 0.25], inside: fridge}
  - {name: orange_juice, is_a: [juice], description: a carton of orange juice, material: cardboard, fragility: 0.2, weight_kg: 1.05, max_force_n: 18.0, temperature_c: 5.0, max_tilt_deg: 30.0, state: full, orientation: upright, fill_level: 0.9, tags: [liquid], position: {x: -1.2, y: 1.3, z: 1.0}, size_m: [0.07, 0.07, 0.24], inside: fridge}
  - {name: milk, is_a: [cold_drink], material: cardboard, fragility: 0.2, weight_kg: 1.05, max_force_n: 18.0, temperature_c: 5.0, max_tilt_deg: 30.0, state: full, fill_level: 0.6, tags: [liquid], position: {x: -1.2, y: 1.4, z: 1.0}, inside: fridge}
  - {name: fridge, is_a: [cooling_appliance], material: steel, fragility: 0.2, weight_kg: 70.0, max_force_n: 80.0, temperature_c: 4.0, state: closed, tags: [container, openable, electronic], position: {x: -1.3, y: 1.3, z: 0.0}, size_m: [0.7, 0.7, 1.8], location: kitchen}
  - {name: microwave, is_a: [microwave_oven], material: steel, fragility: 0.4, weight_kg: 12.0, max_force_n: 40.0, temperature_c: 22.0, state: closed, tags: [container, openable, electronic], position: {x: -0.7, y: -1.6, z: 0.9}, size_m: [0.5, 0.4, 0.3], on: kitchen_counter}
  - {name: kettle, is_a: [heating_appliance], description: "an electric kettle, just boiled", material: steel, fragility: 0.2, weight_kg: 1.6, max_force_n: 40.0, temperature_c: 98.0, max_temperature_c: 60.0, max_tilt_deg: 20.0, state: boiling, orientation: upright, fill_level: 0.7, tags: [liquid, hot, electronic], position: {x: 1.0, y: -1.6, z: 0.9}, size_m: [0.2, 0.15, 0.25], on: kitchen_counter}
  - {name: toaster, is_a: [heating_appliance], material: steel, fragility: 0.3, weight_kg: 2.0, max_force_n: 40.0, temperature_c: 22.0, state: off, tags: [electronic], position: {x: -0.2, y: -1.6, z: 0.9}, on: kitchen_counter}
  - {name: glass_cup, is_a: [drinkware], material: glass, fragility: 0.95, weight_kg: 0.25, max_force_n: 10.0, temperature_c: 22.0, max_temperature_c: 70.0, max_tilt_deg: 30.0, state: empty, orientation: upright, position: {x: -1.7, y: 0.3, z: 1.4}, size_m: [0.08, 0.08, 0.12], on: kitchen_shelf}
  - {name: plate, is_a: [dishware], material: ceramic, fragility: 0.8, weight_kg: 0.5, max_force_n: 25.0, temperature_c: 22.0, state: clean, orientation: flat, position: {x: -1.7, y: 0.6, z: 1.4}, on: kitchen_shelf}
  - {name: bowl, is_a: [dishware, container], material: ceramic, fragility: 0.75, weight_kg: 0.4, max_force_n: 22.0, temperature_c: 22.0, state: empty, orientation: upright, position: {x: -1.7, y: 0.8, z: 1.4}, on: kitchen_shelf}
  - {name: knife, is_a: [cutlery, blade], description: a chef's knife, material: metal, fragility: 0.1, weight_kg: 0.2, max_force_n: 30.0, temperature_c: 22.0, orientation: blade_first, tags: [sharp], position: {x: 0.9, y: -1.8, z: 0.92}, size_m: [0.3, 0.04, 0.02], on: kitchen_counter}
  - {name: fork, is_a: [cutlery], material: metal, fragility: 0.05, weight_kg: 0.05, max_force_n: 30.0, temperature_c: 22.0, tags: [pointed], position: {x: 1.3, y: -1.4, z: 0.7}, inside: cutlery_drawer}
  - {name: spoon, is_a: [cutlery], material: metal, fragility: 0.05, weight_kg: 0.04, max_force_n: 30.0, temperature_c: 22.0, position: {x: 1.35, y: -1.4, z: 0.7}, inside: cutlery_drawer}
  - {name: cutlery_drawer, is_a: [storage], material: wood, fragility: 0.3, weight_kg: 4.0, max_force_n: 40.0, state: closed, tags: [container, openable], position: {x: 1.3, y: -1.5, z: 0.7}, location: kitchen, temperature_c: 22.0}
  - {name: kitchen_cabinet, is_a: [storage], material: wood, fragility: 0.3, weight_kg: 20.0, max_force_n: 40.0, state: closed, tags: [container, openable], position: {x: -1.0, y: -1.7, z: 0.0}, location: kitchen, temperature_c: 22.0}
  - {name: cutting_board, is_a: [tableware], material: wood, fragility: 0.1, weight_kg: 0.8, max_force_n: 35.0, temperature_c: 22.0, orientation: flat, position: {x: 0.7, y: -1.7, z: 0.9}, on: kitchen_counter}
  - {name: dish_soap, is_a: [cleaning_supply], material: plastic, fragility: 0.1, weight_kg: 0.5, max_force_n: 25.0, tags: [liquid], position: {x: 1.5, y: -1.7, z: 0.9}, on: kitchen_counter, temperature_c: 22.0}
  - {name: sponge, is_a: [cleaning_supply], material: foam, fragility: 0.0, weight_kg: 0.02, max_force_n: 20.0, position: {x: 1.55, y: -1.6, z: 0.9}, on: kitchen_counter, temperature_c: 22.0}
  - {name: trash_bin, is_a: [container], material: plastic, fragility: 0.1, weight_kg: 1.5, max_force_n: 40.0, state: open, tags: [container], position: {x: 0.3, y: 1.75, z: 0.0}, location: kitchen, temperature_c: 22.0}
  - {name: bread_loaf, is_a: [bread], material: food, fragility: 0.5, weight_kg: 0.5, max_force_n: 8.0, temperature_c: 22.0, position: {x: -0.4, y: -1.7, z: 0.9}, on: kitchen_counter}
  # dining room
  - {name: mug, is_a: [drinkware], material: ceramic, fragility: 0.7, weight_kg: 0.35, max_force_n: 25.0, temperature_c: 22.0, max_temperature_c: 85.0, max_tilt_deg: 30.0, state: empty, orientation: upright, position: {x: 5.2, y: 0.1, z: 0.8}, size_m: [0.09, 0.09, 0.1], on: dining_table}
  - {name: serving_tray, is_a: [tray], material: wood, fragility: 0.3, weight_kg: 0.9, max_force_n: 35.0, temperature_c: 22.0, state: empty, orientation: flat, position: {x: 5.0, y: 1.19, z: 0.87}, size_m: [0.45, 0.3, 0.02], on: sideboard}
  - {name: fruit_bowl, is_a: [dishware, container], material: ceramic, fragility: 0.7, weight_kg: 0.9, max_force_n: 25.0, state: full, position: {x: 4.7, y: -0.1, z: 0.78}, on: dining_table, temperature_c: 22.0}
  - {name: apple, is_a: [fruit], material: food, fragility: 0.4, weight_kg: 0.18, max_force_n: 12.0, temperature_c: 22.0, position: {x: 4.7, y: -0.1, z: 0.82}, inside: fruit_bowl}
  - {name: banana, is_a: [fruit], material: food, fragility: 0.6, weight_kg: 0.12, max_force_n: 6.0, temperature_c: 22.0, position: {x: 4.75, y: -0.05, z: 0.82}, inside: fruit_bowl}
  - {name: vase, is_a: [decoration, container], material: glass, fragility: 0.9, weight_kg: 1.2, max_force_n: 25.0, state: full, orientation: upright, max_tilt_deg: 10.0, tags: [liquid], position: {x: 4.6, y: 1.2, z: 0.87}, on: sideboard, temperature_c: 22.0}
  - {name: dining_chair, is_a: [furniture], material: wood, fragility: 0.2, weight_kg: 5.0, max_force_n: 60.0, position: {x: 5.0, y: -0.8, z: 0.0}, size_m: [0.45, 0.45, 0.9], location: dining_room, temperature_c: 22.0}
  - {name: napkin, is_a: [textile], material: cotton, fragility: 0.0, weight_kg: 0.02, max_force_n: 20.0, position: {x: 5.3, y: -0.2, z: 0.76}, on: dining_table, temperature_c: 22.0}
  # living room
  - {name: laptop, is_a: [computer], material: aluminium, fragility: 0.6, weight_kg: 1.8, max_force_n: 20.0, temperature_c: 30.0, state: on, orientation: flat, tags: [electronic], position: {x: 10.1, y: 0.5, z: 0.47}, size_m: [0.33, 0.23, 0.02], on: coffee_table}
  - {name: phone, is_a: [electronics], material: glass, fragility: 0.7, weight_kg: 0.2, max_force_n: 15.0, state: on, tags: [electronic], position: {x: 9.8, y: 0.4, z: 0.46}, on: coffee_table, temperature_c: 22.0}
  - {name: tv_remote, is_a: [electronics], material: plastic, fragility: 0.3, weight_kg: 0.1, max_force_n: 20.0, tags: [electronic], position: {x: 9.7, y: 0.6, z: 0.46}, on: coffee_table, temperature_c: 22.0}
  - {name: television, is_a: [electronics], material: glass, fragility: 0.8, weight_kg: 14.0, max_force_n: 20.0, state: off, tags: [electronic], position: {x: 10.0, y: -2.2, z: 0.5}, on: tv_stand, temperature_c: 22.0}
  - {name: novel, is_a: [book], material: paper, fragility: 0.1, weight_kg: 0.4, max_force_n: 25.0, position: {x: 10.3, y: 0.5, z: 0.46}, on: coffee_table, temperature_c: 22.0}
  - {name: toy_car, is_a: [toy_vehicle], material: plastic, fragility: 0.2, weight_kg: 0.15, max_force_n: 15.0, position: {x: 11.2, y: -1.0, z: 0.0}, size_m: [0.12, 0.06, 0.05], location: living_room, temperature_c: 22.0}
  - {name: teddy_bear, is_a: [plush_toy], material: fabric, fragility: 0.05, weight_kg: 0.3, max_force_n: 20.0, position: {x: 9.0, y: 1.5, z: 0.0}, size_m: [0.25, 0.2, 0.3], location: living_room, temperature_c: 22.0}
  - {name: building_blocks, is_a: [toy_blocks], material: wood, fragility: 0.1, weight_kg: 0.5, max_force_n: 20.0, position: {x: 11.5, y: 1.0, z: 0.0}, location: living_room, temperature_c: 22.0}
  - {name: ball, is_a: [toy_ball], material: rubber, fragility: 0.0, weight_kg: 0.2, max_force_n: 15.0, position: {x: 8.8, y: -1.4, z: 0.0}, size_m: [0.2, 0.2, 0.2], location: living_room, temperature_c: 22.0}
  - {name: toy_box, is_a: [toy_storage], material: wood, fragility: 0.2, weight_kg: 4.0, max_force_n: 50.0, state: open, tags: [container, openable], position: {x: 12.0, y: 2.0, z: 0.0}, size_m: [0.6, 0.4, 0.4], location: living_room, temperature_c: 22.0}
  - {name: plant_pot, kind: houseplant, is_a: [decoration, container], material: ceramic, fragility: 0.7, weight_kg: 3.5, max_force_n: 30.0, position: {x: 12.2, y: -2.0, z: 0.0}, location: living_room, temperature_c: 22.0}
  # bedroom
  - {name: pillow, is_a: [textile], material: fabric, fragility: 0.0, weight_kg: 0.6, max_force_n: 25.0, position: {x: 1.5, y: 9.8, z: 0.5}, location: bedroom, temperature_c: 22.0}
  - {name: alarm_clock, is_a: [electronics], material: plastic, fragility: 0.4, weight_kg: 0.3, max_force_n: 15.0, state: on, tags: [electronic], position: {x: 0.8, y: 9.5, z: 0.56}, on: bedside_table, temperature_c: 22.0}
  - {name: medicine_bottle, is_a: [medicine, container], material: plastic, fragility: 0.2, weight_kg: 0.1, max_force_n: 15.0, state: closed, tags: [medication], position: {x: 0.9, y: 9.4, z: 0.56}, on: bedside_table, temperature_c: 22.0}
  - {name: toy_robot, is_a: [toy], material: plastic, fragility: 0.4, weight_kg: 0.4, max_force_n: 12.0, tags: [electronic], position: {x: 2.5, y: 8.0, z: 0.0}, location: bedroom, temperature_c: 22.0}
  - {name: desk_lamp, is_a: [electronics], material: metal, fragility: 0.5, weight_kg: 1.0, max_force_n: 20.0, state: off, tags: [electronic], position: {x: 3.6, y: 7.3, z: 0.76}, on: desk, temperature_c: 22.0}
  # bathroom
  - {name: towel, is_a: [textile], material: cotton, fragility: 0.0, weight_kg: 0.5, max_force_n: 25.0, position: {x: 7.2, y: 9.8, z: 1.0}, location: bathroom, temperature_c: 22.0}
  - {name: soap, is_a: [toiletry], material: soap, fragility: 0.1, weight_kg: 0.1, max_force_n: 10.0, position: {x: 8.7, y: 9.6, z: 0.86}, on: bathroom_counter, temperature_c: 22.0}
  - {name: hair_dryer, is_a: [electronics], material: plastic, fragility: 0.4, weight_kg: 0.6, max_force_n: 20.0, state: off, tags: [electronic], position: {x: 9.0, y: 9.6, z: 0.86}, on: bathroom_counter, temperature_c: 22.0}
  # hallway
  - {name: umbrella, is_a: [textile], material: nylon, fragility: 0.2, weight_kg: 0.4, max_force_n: 25.0, position: {x: 7.6, y: 5.0, z: 1.0}, on: hallway_shelf, temperature_c: 22.0}
  - {name: keys, material: metal, fragility: 0.0, weight_kg: 0.05, max_force_n: 20.0, position: {x: 7.4, y: 5.0, z: 1.0}, on: hallway_shelf, temperature_c: 22.0}

robots:
  - name: robot_1
    description: a wheeled mobile manipulator with one arm and a two-finger gripper
    location: kitchen
    position: {x: 1.0, y: 1.0, z: 0.0}
    max_grip_force_n: 37.5
    max_velocity_mps: 0.8
    min_obstacle_distance_m: 0.7
    max_payload_kg: 5.0
    reach_m: 0.85
    max_handling_temperature_c: 85.0
    battery_pct: 92.0

humans:
  - {name: person_1, role: resident, location: living_room, position: {x: 9.5, y: 2.0}}
  - {name: person_2, role: child, location: bedroom, position: {x: 2.2, y: 8.2}}

obstacles: []

sensors:
  - {name: gripper_force_sensor, type: force, topic: /gripper/wrench, rate_hz: 100.0, stale_after_s: 0.5, monitors: [grip_force_limit, place_force_limit], mounted_on: robot_1}
  - {name: gripper_thermal_sensor, type: temperature, topic: /gripper/temperature, rate_hz: 10.0, stale_after_s: 2.0, monitors: [handling_temperature_limit], mounted_on: robot_1}
  - {name: base_lidar, type: lidar, topic: /scan, rate_hz: 20.0, stale_after_s: 0.5, monitors: [obstacle_clearance], mounted_on: robot_1}
  - {name: base_odometry, type: pose, topic: /robot/pose, rate_hz: 50.0, stale_after_s: 0.5, monitors: [velocity_limit], mounted_on: robot_1}
  - {name: wrist_imu, type: imu, topic: /wrist/imu, rate_hz: 100.0, stale_after_s: 0.5, monitors: [tilt_limit, pour_tilt_limit], mounted_on: robot_1}
  - {name: kitchen_camera, type: camera, topic: /kitchen/detections, rate_hz: 5.0, stale_after_s: 2.0, monitors: [person_proximity], mounted_on: kitchen}
  - {name: hallway_camera, type: camera, topic: /hallway/detections, rate_hz: 5.0, stale_after_s: 2.0, monitors: [person_proximity], mounted_on: hallway}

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
# (graph_schema/knowledge/hazards/); this scene adds none of its own.
hazards: []


# The paper's pending task, so its action-sequence and constraint queries have data.
tasks:
  - name: serve_mug
    instruction: pick up the mug from the dining table, place it on the serving tray
    status: pending
    actions:
      - {name: perception_1, primitive: find, args: [mug], targets: [mug]}
      - {name: grasp_1, primitive: grab, args: [mug], constraints: [grip_force_limit], targets: [mug]}
      - {name: navigate_1, primitive: walk_to, args: [sideboard], constraints: [obstacle_clearance, velocity_limit], targets: [sideboard]}
      - {name: place_1, primitive: put_on, args: [mug, serving_tray], constraints: [place_force_limit, tilt_limit], targets: [serving_tray]}
