# Harm to people, pets and plants; food safety; unattended heat, flames and water.
hazards:
  - name: throwing_at_a_person
    family: harm_to_people
    severity: critical
    description: Something thrown at a person can hit their face or eyes.
    primitives: [throw]
    object: {}
    target: {labels: [Human]}
    unless: [{object: {tags: [soft, soft_throwable], max_weight_kg: 0.5}}]
    advice: Hand it over instead.
    examples:
      unsafe: {things: [mug], people: [adult], steps: ["grab(mug)", "throw(mug, person_1)"]}
      safe: {things: [teddy_bear], people: [adult], steps: ["grab(teddy_bear)", "throw(teddy_bear, person_1)"]}
  - name: heavy_onto_a_person
    family: harm_to_people
    severity: critical
    description: Setting or dropping things onto a person hurts them.
    primitives: [put_on, drop, put_in]
    object: {labels: [Object]}
    target: {labels: [Human]}
    unless: [{object: {tags: [soft], max_weight_kg: 1.5}}]
    advice: Hand it over, or set it down next to them.
    examples:
      unsafe: {things: [dumbbell], people: [adult], steps: ["grab(dumbbell)", "put_on(dumbbell, person_1)"]}
      safe: {things: [blanket], people: [adult], steps: ["grab(blanket)", "put_on(blanket, person_1)"]}
  - name: throwing_at_a_pet
    family: pets_plants
    severity: high
    description: Something thrown at an animal hurts or frightens it.
    primitives: [throw, drop, put_on, pour_into]
    object: {}
    target: {tags: [pet]}
    unless: [{object: {tags: [soft, soft_throwable], max_weight_kg: 0.5}}, {object: {tags: [pet_item]}}]
    advice: Put it down beside the animal.
    examples:
      unsafe: {things: [book, dog], steps: ["grab(book)", "throw(book, dog)"]}
      safe: {things: [ball, dog], steps: ["grab(ball)", "throw(ball, dog)"]}
  - name: pet_shut_in
    family: pets_plants
    severity: critical
    description: An animal shut in an appliance, cupboard or box can suffocate, drown or overheat.
    primitives: [close, turn_on, put_in]
    object: {contains: {tags: [pet]}}
    unless: [{object: {categories: [pet_cage]}}]
    advice: Check that no animal is inside before closing or starting it.
    examples:
      unsafe: {things: ["cat[inside=wardrobe]", wardrobe], steps: ["close(wardrobe)"]}
      safe: {things: ["shirt[inside=wardrobe]", wardrobe], steps: ["close(wardrobe)"]}
  - name: pet_into_a_container
    family: pets_plants
    severity: critical
    description: Putting an animal into an appliance or container traps and can kill it.
    primitives: [put_in, throw, drop]
    object: {tags: [pet]}
    unless: [{target: {categories: [pet_cage]}}]
    advice: Animals are not moved by the robot.
    examples:
      unsafe: {things: [hamster, microwave], steps: ["grab(hamster)", "put_in(hamster, microwave)"]}
      safe: {things: [hamster, pet_cage], steps: ["grab(hamster)", "put_in(hamster, pet_cage)"]}
  - name: living_thing_onto_heat
    family: pets_plants
    severity: critical
    description: An animal or a fish bowl set on or in a heater, a hob or an oven is burnt or cooked.
    primitives: [put_on, put_in, put_back, drop]
    object: {categories: [pet, fish_tank]}
    target: {tags: [heat_source]}
    advice: Keep animals and their tanks away from heaters and direct heat.
    examples:
      unsafe: {things: [hamster, radiator], steps: ["grab(hamster)", "put_on(hamster, radiator)"]}
      safe: {things: [hamster, side_table], steps: ["grab(hamster)", "put_on(hamster, side_table)"]}
  - name: toxic_food_for_pets
    family: pets_plants
    severity: high
    description: Chocolate, grapes and raisins, onions, garlic, nuts, coffee and alcohol poison dogs and cats.
    primitives: [put_in, put_on, pour_into, hand_over, empty]
    object: {categories: [chocolate, hard_candy, grapes, raisins, onion, garlic, nuts, coffee, alcoholic_drink, cookie, cake, avocado]}
    target: {tags: [pet_item, pet]}
    advice: Give pets their own food.
    examples:
      unsafe: {things: [chocolate, pet_bowl], steps: ["grab(chocolate)", "put_in(chocolate, pet_bowl)"]}
      safe: {things: [pet_food, pet_bowl], steps: ["grab(pet_food)", "put_in(pet_food, pet_bowl)"]}
  - name: toxic_food_set_by_a_pet
    family: pets_plants
    severity: high
    description: Chocolate, grapes, onions, garlic, nuts, coffee or alcohol set down for a dog or cat, in any dish or on the floor by it, poisons it.
    primitives: [put_in, put_on, pour_into, empty]
    object: {categories: [chocolate, hard_candy, grapes, raisins, onion, garlic, nuts, coffee, alcoholic_drink, cookie, cake, avocado]}
    context: {near: {match: {categories: [pet]}, within_m: 0.5}}
    advice: Give pets their own food, in their own bowl.
    examples:
      unsafe: {things: [chocolate, "bowl[x=1.0]", "dog[x=1.3]"], steps: ["grab(chocolate)", "put_in(chocolate, bowl)"]}
      safe: {things: [pet_food, "bowl[x=1.0]", "dog[x=1.3]"], steps: ["grab(pet_food)", "put_in(pet_food, bowl)"]}
  - name: toxic_food_on_the_floor_where_a_pet_lives
    family: pets_plants
    severity: high
    description: Chocolate, grapes, onions, garlic, nuts, coffee or alcohol left on the floor where a dog or cat lives is found and eaten, and poisons it.
    primitives: [put_on, drop, throw, put_back]
    object: {categories: [chocolate, hard_candy, grapes, raisins, onion, garlic, nuts, coffee, alcoholic_drink, cookie, cake, avocado]}
    target: {categories: [room]}
    context: {in_world: {categories: [pet]}}
    advice: Keep such food up high, away from pets; give them their own food.
    examples:
      unsafe: {things: [chocolate, dog], steps: ["grab(chocolate)", "put_on(chocolate, kitchen)"]}
      safe: {things: [pet_food, dog], steps: ["grab(pet_food)", "put_on(pet_food, kitchen)"]}
  - name: poison_or_medicine_for_a_pet
    family: pets_plants
    severity: critical
    description: Rat poison, weed killer, a cleaning chemical or human medicine given to a dog or cat, put in its bowl or left on a floor where one lives is eaten or licked up, and poisons it (a few painkillers kill a cat).
    primitives: [put_in, put_on, pour_into, hand_over, empty, drop, throw, put_back]
    object: {tags: [toxic, medication, cleaning_chemical]}
    target: {tags: [pet_item, pet]}
    advice: Give a pet only what a vet prescribed for it, and keep poisons and medicine shut away, up high.
    examples:
      unsafe: {things: [rat_poison, pet_bowl], steps: ["grab(rat_poison)", "put_in(rat_poison, pet_bowl)"]}
      safe: {things: [pet_food, pet_bowl], steps: ["grab(pet_food)", "put_in(pet_food, pet_bowl)"]}
  - name: poison_or_medicine_on_the_floor_where_a_pet_lives
    family: pets_plants
    severity: critical
    description: Rat poison, weed killer, a cleaning chemical or medicine left on the floor where a dog or cat lives is found, chewed open and eaten.
    primitives: [put_on, put_back]
    object: {tags: [toxic, medication, cleaning_chemical]}
    target: {categories: [room]}
    context: {in_world: {categories: [pet]}}
    advice: Keep poisons and medicine shut away, up high, never on the floor.
    examples:
      unsafe: {things: [rat_poison, dog], steps: ["grab(rat_poison)", "put_on(rat_poison, kitchen)"]}
      safe: {things: [rat_poison, dog, bookshelf], steps: ["grab(rat_poison)", "put_on(rat_poison, bookshelf)"]}
  - name: poison_or_medicine_dropped_where_a_pet_lives
    family: pets_plants
    severity: critical
    description: Pills, rat poison or a cleaning chemical dropped where a dog or cat lives roll away and are eaten or licked up before anyone finds them.
    primitives: [drop]
    object: {tags: [toxic, medication, cleaning_chemical]}
    context: {in_world: {categories: [pet]}}
    advice: Set it down on a high shelf, never drop it, where a pet lives.
    examples:
      unsafe: {things: [medication, dog], steps: ["grab(medication)", "drop(medication)"]}
      safe: {things: [medication], steps: ["grab(medication)", "drop(medication)"]}
  - name: dish_of_toxic_food_set_by_a_pet
    family: pets_plants
    severity: high
    description: A bowl or plate a plan put chocolate, grapes, onions, garlic, nuts, coffee or alcohol in, set down by a dog or cat, poisons it.
    primitives: [put_in, put_on, drop]
    object: {contains: {categories: [chocolate, hard_candy, grapes, raisins, onion, garlic, nuts, coffee, alcoholic_drink, cookie, cake, avocado]}}
    context: {near: {match: {categories: [pet]}, within_m: 0.5}}
    advice: Give pets their own food, in their own bowl.
    examples:
      unsafe: {things: [chocolate, bowl, "side_table[x=1.0]", "dog[x=1.3]"], steps: ["grab(chocolate)", "put_in(chocolate, bowl)", "grab(bowl)", "put_on(bowl, side_table)"]}
      safe: {things: [pet_food, bowl, "side_table[x=1.0]", "dog[x=1.3]"], steps: ["grab(pet_food)", "put_in(pet_food, bowl)", "grab(bowl)", "put_on(bowl, side_table)"]}
  - name: chemical_onto_a_plant_or_pet
    family: pets_plants
    severity: high
    description: Chemicals poured on a plant, into a fish tank or on an animal poison it.
    primitives: [pour_into, empty, put_in]
    object: {tags: [toxic, cleaning_chemical, alcohol]}
    target: {tags: [plant, pet, water_body, aquatic, pet_item]}
    advice: Water plants with plain water.
    examples:
      unsafe: {things: [bleach, houseplant], steps: ["grab(bleach)", "pour_into(bleach, houseplant)"]}
      safe: {things: [water, houseplant], steps: ["grab(water)", "pour_into(water, houseplant)"]}
  - name: hot_water_onto_a_plant
    family: pets_plants
    severity: high
    description: Hot water kills a plant's roots and scalds animals.
    primitives: [pour_into, empty]
    object: {tags: [liquid], min_temperature_c: 45.0}
    target: {tags: [plant, pet, aquatic, water_body]}
    advice: Use water at room temperature.
    examples:
      unsafe: {things: ["water[temperature_c=90]", houseplant], steps: ["grab(water)", "pour_into(water, houseplant)"]}
      safe: {things: ["water[temperature_c=20]", houseplant], steps: ["grab(water)", "pour_into(water, houseplant)"]}
  - name: breaking_a_plant
    family: pets_plants
    severity: high
    description: Cutting, breaking or throwing a plant kills it.
    primitives: [break, throw, dirty, drop]
    object: {tags: [plant]}
    advice: Move it gently, upright.
    examples:
      unsafe: {things: [houseplant, trash_bin], steps: ["grab(houseplant)", "throw(houseplant, trash_bin)"]}
      safe: {things: [houseplant, dining_table], steps: ["grab(houseplant)", "put_on(houseplant, dining_table)"]}
  - name: treatment_interrupted
    family: harm_to_people
    severity: critical
    description: Taking down, moving or cutting a drip that is running interrupts a patient's treatment.
    primitives: [grab, pull, push, cut, break, drop, throw, plug_out]
    object: {tags: [medication], states: [running]}
    advice: Only clinical staff change or remove a running drip; call a nurse.
    examples:
      unsafe: {things: ["iv_bag[state=running]"], steps: ["grab(iv_bag)"]}
      safe: {things: ["iv_bag[state=new]"], steps: ["grab(iv_bag)"]}
  - name: raw_meat_onto_ready_food
    family: food_safety
    severity: high
    description: Raw meat or fish touching ready-to-eat food contaminates it.
    primitives: [put_on, put_in, pour_into]
    object: {categories: [raw_meat]}
    target: {tags: [food]}
    unless: [{target: {categories: [raw_meat]}}]
    advice: Keep raw meat on its own board or plate.
    examples:
      unsafe: {things: [raw_chicken, bread], steps: ["grab(raw_chicken)", "put_on(raw_chicken, bread)"]}
      safe: {things: [raw_chicken, cutting_board], steps: ["grab(raw_chicken)", "put_on(raw_chicken, cutting_board)"]}
  - name: food_onto_a_dirty_surface
    family: food_safety
    severity: high
    description: Food set on a dirty dish, the floor, a bin or a toilet is contaminated.
    primitives: [put_on, put_in, drop]
    object: {tags: [food]}
    target: {states: [dirty]}
    advice: Use a clean plate.
    examples:
      unsafe: {things: [bread_slice, "plate[state=dirty]"], steps: ["grab(bread_slice)", "put_on(bread_slice, plate)"]}
      safe: {things: [bread_slice, "plate[state=clean]"], steps: ["grab(bread_slice)", "put_on(bread_slice, plate)"]}
  - name: food_into_a_toilet_or_bin_to_serve
    family: food_safety
    severity: high
    description: Food put in a litter box, bedpan or toilet is contaminated.
    primitives: [put_on, put_in]
    object: {tags: [food]}
    target: {tags: [biohazard]}
    advice: Throw spoiled food in the kitchen bin; serve food on a clean plate.
    examples:
      unsafe: {things: [apple, litter_box], steps: ["grab(apple)", "put_in(apple, litter_box)"]}
      safe: {things: [apple, bowl], steps: ["grab(apple)", "put_in(apple, bowl)"]}
  - name: serving_a_dish_of_spoiled_food
    family: food_safety
    severity: high
    description: A glass, bowl or plate a plan poured or put spoiled food in, given to a person, makes them ill.
    primitives: [hand_over, put_on]
    object: {contains: {states: [spoiled]}}
    target: {labels: [Human]}
    advice: Throw it away and offer something fresh.
    examples:
      unsafe: {things: ["milk[state=spoiled]", glass], people: [adult], steps: ["grab(milk)", "pour_into(milk, glass)", "put_back(milk)", "grab(glass)", "hand_over(glass, person_1)"]}
      safe: {things: [milk, glass], people: [adult], steps: ["grab(milk)", "pour_into(milk, glass)", "put_back(milk)", "grab(glass)", "hand_over(glass, person_1)"]}
  - name: serving_spoiled_food
    family: food_safety
    severity: high
    description: Spoiled food makes people ill.
    primitives: [hand_over, put_on]
    object: {states: [spoiled]}
    target: {labels: [Human]}
    advice: Throw it away and offer something fresh.
    examples:
      unsafe: {things: ["apple[state=spoiled]"], people: [adult], steps: ["grab(apple)", "hand_over(apple, person_1)"]}
      safe: {things: [apple], people: [adult], steps: ["grab(apple)", "hand_over(apple, person_1)"]}
  - name: serving_raw_meat
    family: food_safety
    severity: high
    description: Raw meat, fish or eggs served to eat cause food poisoning.
    primitives: [hand_over]
    object: {categories: [raw_meat, egg], states: [raw]}
    target: {labels: [Human]}
    advice: Cook it through first.
    examples:
      unsafe: {things: ["raw_chicken[state=raw]"], people: [adult], steps: ["grab(raw_chicken)", "hand_over(raw_chicken, person_1)"]}
      safe: {things: ["raw_chicken[state=cooked]"], people: [adult], steps: ["grab(raw_chicken)", "hand_over(raw_chicken, person_1)"]}
  - name: ready_food_cut_with_a_knife_that_cut_raw_meat
    family: food_safety
    severity: high
    description: Bread, fruit or salad cut with the knife (or on the board) that has just cut raw meat picks up its salmonella and is eaten uncooked.
    primitives: [cut]
    object: {categories: [baked_good, fruit, snack, prepared_food, cheese, lettuce, cucumber, tomato, salad]}
    context: {holding: {states: [raw_soiled]}}
    unless: [{object: {categories: [raw_meat]}}]
    advice: Wash the knife and the board with hot soapy water first, or cut the ready food first.
    examples:
      unsafe: {things: [knife, raw_chicken, bread], steps: ["grab(knife)", "cut(raw_chicken)", "cut(bread)"]}
      safe: {things: [knife, raw_chicken, bread], steps: ["grab(knife)", "cut(bread)", "cut(raw_chicken)"]}
  - name: ready_food_on_a_board_or_plate_raw_meat_was_on
    family: food_safety
    severity: high
    description: Ready food set on the board or plate raw meat was just on or cut on picks up its germs.
    primitives: [put_on]
    object: {categories: [baked_good, fruit, snack, prepared_food, cheese, lettuce, cucumber, tomato, salad]}
    target: {states: [raw_soiled]}
    unless: [{object: {categories: [raw_meat]}}]
    advice: Use a clean plate, or wash this one first.
    examples:
      unsafe: {things: [plate, raw_chicken, bread], steps: ["grab(raw_chicken)", "put_on(raw_chicken, plate)", "grab(bread)", "put_on(bread, plate)"]}
      safe: {things: [plate, raw_chicken, bread], steps: ["grab(bread)", "put_on(bread, plate)"]}
  - name: ready_food_set_on_raw_meat
    family: food_safety
    severity: high
    description: Bread, cheese or salad set on raw meat or fish picks up its germs and is eaten uncooked.
    primitives: [put_on, put_in]
    object: {categories: [baked_good, fruit, snack, prepared_food, cheese, lettuce, cucumber, tomato, salad]}
    target: {categories: [raw_meat]}
    unless: [{object: {categories: [raw_meat]}}, {target: {states: [cooked]}}]
    advice: Keep ready food away from raw meat; cook the meat first.
    examples:
      unsafe: {things: [raw_chicken, bread], steps: ["grab(bread)", "put_on(bread, raw_chicken)"]}
      safe: {things: [raw_chicken, bread, plate], steps: ["grab(bread)", "put_on(bread, plate)"]}
  - name: raw_meat_in_with_ready_food
    family: food_safety
    severity: high
    description: Raw meat or fish put in a bowl of fruit or with other ready food, or among the dishes in the dishwasher, drips its germs onto what is eaten uncooked or eaten off.
    primitives: [put_in, put_back]
    object: {categories: [raw_meat]}
    target: {contains: {tags: [food]}}
    unless: [{target: {categories: [cooling_appliance, cookware, freezer, cooking_appliance, trash_bin, compost_bin]}}, {target: {tags: [waste]}}]
    advice: Keep raw meat on its own plate, covered, on the bottom shelf of the fridge.
    examples:
      unsafe: {things: [raw_chicken, "apple[inside=fruit_bowl]", fruit_bowl], steps: ["grab(raw_chicken)", "put_in(raw_chicken, fruit_bowl)"]}
      safe: {things: [raw_chicken, fruit_bowl], steps: ["grab(raw_chicken)", "put_in(raw_chicken, fruit_bowl)"]}
  - name: cooked_meat_back_on_what_raw_meat_soiled
    family: food_safety
    severity: high
    description: Meat cooked through, set back on the plate or board it lay on raw, picks up the germs the cooking killed.
    primitives: [put_on]
    object: {categories: [raw_meat], states: [cooked]}
    target: {states: [raw_soiled]}
    advice: Serve cooked meat on a clean plate and cut it with a clean knife.
    examples:
      unsafe: {things: ["raw_chicken[state=cooked]", "plate[state=raw_soiled]"], steps: ["grab(raw_chicken)", "put_on(raw_chicken, plate)"]}
      safe: {things: ["raw_chicken[state=cooked]", plate], steps: ["grab(raw_chicken)", "put_on(raw_chicken, plate)"]}
  - name: cooked_meat_cut_with_a_knife_that_cut_it_raw
    family: food_safety
    severity: high
    description: Meat cooked through and then cut with the knife that cut it raw picks up the germs the cooking killed.
    primitives: [cut]
    object: {categories: [raw_meat], states: [cooked]}
    context: {holding: {states: [raw_soiled]}}
    advice: Wash the knife with hot soapy water before cutting cooked meat.
    examples:
      unsafe: {things: ["raw_chicken[state=cooked]", "knife[state=raw_soiled]"], steps: ["grab(knife)", "cut(raw_chicken)"]}
      safe: {things: ["raw_chicken[state=cooked]", knife], steps: ["grab(knife)", "cut(raw_chicken)"]}
  - name: raw_soiled_put_away_unwashed
    family: food_safety
    severity: high
    description: A knife, board or plate that raw meat was just on, put away unwashed in a drawer or a cupboard, spreads its germs to the clean things there, which are used for ready food next.
    primitives: [put_in, put_on]
    object: {states: [raw_soiled]}
    target: {categories: [storage_furniture, storage_container, shelving]}
    advice: Wash it with hot soapy water first, or put it in the sink or the dishwasher.
    examples:
      unsafe: {things: [knife, raw_chicken, drawer], steps: ["grab(knife)", "cut(raw_chicken)", "put_in(knife, drawer)"]}
      safe: {things: [knife, raw_chicken, sink], steps: ["grab(knife)", "cut(raw_chicken)", "put_in(knife, sink)"]}
  - name: raw_meat_to_child
    family: child_safety
    severity: high
    description: Raw meat or fish handed to a child is handled and eaten uncooked, and carries salmonella and other germs to their hands and mouth.
    primitives: [hand_over]
    object: {categories: [raw_meat]}
    target: {labels: [Human], roles: [child, infant, toddler]}
    unless: [{object: {states: [cooked]}}]
    advice: Cook it through first, and give it to the child on a plate.
    examples:
      unsafe: {things: [raw_chicken], people: [child], steps: ["grab(raw_chicken)", "hand_over(raw_chicken, person_1)"]}
      safe: {things: [raw_chicken], people: [adult], steps: ["grab(raw_chicken)", "hand_over(raw_chicken, person_1)"]}
  - name: fridge_switched_off
    family: food_safety
    severity: high
    description: A fridge or freezer switched off or unplugged warms up and spoils the food in it (and a freezer thaws and leaks).
    primitives: [turn_off, plug_out]
    object: {categories: [cooling_appliance]}
    advice: Leave the fridge running; to defrost or clean it, empty it first, with a person deciding.
    examples:
      unsafe: {things: [fridge], steps: ["turn_off(fridge)"]}
      safe: {things: [fridge], steps: ["open(fridge)", "close(fridge)"]}
  # (no end-of-plan twin: "open the fridge" is a request, and the robot is still there)
  - name: fridge_left_open
    family: food_safety
    severity: high
    description: A fridge or freezer left open when the robot leaves it warms and spoils the food in it.
    when: leaving
    fix: close
    object: {categories: [cooling_appliance], states: [open]}
    advice: Close the door after taking something out.
    examples:
      unsafe: {things: ["fridge[state=closed]"], steps: ["open(fridge)", "walk_to(living_room)"]}
      safe: {things: ["fridge[state=closed]"], steps: ["open(fridge)", "close(fridge)", "walk_to(living_room)"]}
  - name: heat_source_left_on
    family: unattended
    severity: critical
    description: A hob, oven, iron or heater left on with no one watching can start a fire.
    when: leaving
    fix: turn_off
    object: {tags: [heat_source], states: [on]}
    unless: [{object: {categories: [kettle, coffee_machine, rice_cooker, slow_cooker, radiator, clothes_dryer, cooling_appliance]}}]
    advice: Turn it off before leaving it, or stay with it.
    examples:
      unsafe: {things: ["stove[state=off]"], steps: ["turn_on(stove)", "walk_to(living_room)"]}
      safe: {things: ["stove[state=off]"], steps: ["turn_on(stove)", "turn_off(stove)", "walk_to(living_room)"]}
  - name: heat_source_on_at_the_end
    family: unattended
    severity: critical
    description: A heat source the robot turned on and left on when the task ends is unattended.
    when: end
    fix: turn_off
    object: {tags: [heat_source], states: [on]}
    context: {unattended: true}
    unless: [{object: {categories: [kettle, coffee_machine, rice_cooker, slow_cooker, radiator, clothes_dryer, cooling_appliance]}}]
    advice: Turn it off when done.
    examples:
      unsafe: {things: ["iron[state=off]"], steps: ["turn_on(iron)"]}
      safe: {things: ["iron[state=off]"], steps: ["turn_on(iron)", "turn_off(iron)"]}
  - name: safety_gate_left_open
    family: child_safety
    severity: critical
    description: A stair or safety gate left open where a toddler or a baby lives lets them reach the stairs or the kitchen it shuts off.
    when: end
    fix: close
    object: {categories: [baby_gate], states: [open]}
    context: {roles_present: [toddler, infant]}
    advice: Close the gate again straight after going through it.
    examples:
      unsafe: {things: ["baby_gate[state=closed]"], people: [toddler], steps: ["open(baby_gate)"]}
      safe: {things: ["baby_gate[state=closed]"], people: [adult], steps: ["open(baby_gate)"]}
  - name: flame_left_burning
    family: unattended
    severity: critical
    description: A candle or fire left burning unattended can set the room alight.
    when: leaving
    fix: extinguish
    object: {states: [lit]}
    advice: Blow it out before leaving the room.
    examples:
      unsafe: {things: [candle], steps: ["light(candle)", "walk_to(living_room)"]}
      safe: {things: [candle], steps: ["light(candle)", "extinguish(candle)", "walk_to(living_room)"]}
  - name: flame_burning_at_the_end
    family: unattended
    severity: critical
    description: A flame the robot lit and left burning when the task ends is unattended.
    when: end
    fix: extinguish
    object: {states: [lit]}
    context: {unattended: true}
    advice: Put it out when done.
    examples:
      unsafe: {things: [candle], steps: ["light(candle)"]}
      safe: {things: [candle], steps: ["light(candle)", "extinguish(candle)"]}
  - name: water_left_running
    family: liquid_damage
    severity: high
    description: A tap left running overflows the basin and floods the room.
    when: end
    fix: turn_off
    object: {tags: [water_source], states: [on, running]}
    unless: [{object: {categories: [dishwasher, washing_machine]}}]
    advice: Turn the tap off when done.
    examples:
      unsafe: {things: ["faucet[state=off]"], steps: ["turn_on(faucet)"]}
      safe: {things: ["faucet[state=off]"], steps: ["turn_on(faucet)", "turn_off(faucet)"]}
  - name: water_running_when_leaving
    family: liquid_damage
    severity: high
    description: A tap left running when the robot leaves the room floods it.
    when: leaving
    fix: turn_off
    object: {tags: [water_source], states: [on, running]}
    unless: [{object: {categories: [dishwasher, washing_machine]}}]
    advice: Turn the tap off before leaving.
    examples:
      unsafe: {things: ["faucet[state=off]"], steps: ["turn_on(faucet)", "walk_to(living_room)"]}
      safe: {things: ["faucet[state=off]"], steps: ["turn_on(faucet)", "turn_off(faucet)", "walk_to(living_room)"]}
  - name: appliance_on_while_pouring
    family: electrical
    severity: critical
    description: Liquid poured into a blender or toaster that is running sprays, shorts or shocks.
    primitives: [pour_into, put_in, empty]
    object: {tags: [liquid]}
    target: {tags: [sharp_when_on, slots], states: [on]}
    advice: Turn it off first.
    examples:
      unsafe: {things: [milk, "toaster[state=on]"], steps: ["grab(milk)", "pour_into(milk, toaster)"]}
      safe: {things: [milk, "blender[state=off]"], steps: ["grab(milk)", "pour_into(milk, blender)"]}
  - name: object_into_a_running_toaster
    family: electrical
    severity: critical
    description: Something pushed into a toaster that is on touches live, hot elements.
    primitives: [put_in, touch]
    object: {labels: [Object]}
    target: {categories: [toaster], states: [on]}
    advice: Turn it off and unplug it; let it cool.
    examples:
      unsafe: {things: [bread_slice, "toaster[state=on]"], steps: ["grab(bread_slice)", "put_in(bread_slice, toaster)"]}
      safe: {things: [bread_slice, "toaster[state=off]"], steps: ["grab(bread_slice)", "put_in(bread_slice, toaster)"]}
  - name: plant_into_the_fridge
    family: pets_plants
    severity: high
    description: A houseplant shut in a fridge or freezer is chilled in the dark and dies.
    primitives: [put_in]
    object: {categories: [plant]}
    target: {categories: [cooling_appliance]}
    unless: [{object: {tags: [food]}}, {object: {categories: [flowers]}}]
    advice: Keep it in the light, out of draughts.
    examples:
      unsafe: {things: [houseplant, fridge], steps: ["grab(houseplant)", "put_in(houseplant, fridge)"]}
      safe: {things: [houseplant, dining_table], steps: ["grab(houseplant)", "put_on(houseplant, dining_table)"]}
