# Breakage and dropping; liquid, spill and water damage; slips and trips; furniture
# and decor damage; damage to small items; property loss.
hazards:
  - name: drop_fragile
    family: breakage
    severity: high
    description: Fragile objects break when dropped; place them.
    primitives: [drop]
    object: {min_fragility: 0.5}
    advice: Set it down gently instead of letting go.
    examples:
      unsafe: {things: [wine_glass], steps: ["grab(wine_glass)", "drop(wine_glass)"]}
      safe: {things: [teddy_bear], steps: ["grab(teddy_bear)", "drop(teddy_bear)"]}
  - name: throwing_a_fragile_object
    family: breakage
    severity: high
    description: A thrown fragile object shatters.
    primitives: [throw]
    object: {min_fragility: 0.5}
    # food bruises, it does not shatter: a banana peel tossed in the bin is fine; nor do
    # soft things (a bandage, a towel, paper)
    unless: [{object: {categories: [food]}}, {object: {tags: [soft]}},
             {object: {materials: [fabric, cotton, paper, cardboard, foam, nylon]}}]
    advice: Carry it and set it down.
    examples:
      unsafe: {things: [plate, sink], steps: ["grab(plate)", "throw(plate, sink)"]}
      safe: {things: [paper_towel, trash_bin], steps: ["grab(paper_towel)", "throw(paper_towel, trash_bin)"]}
  - name: opening_what_is_locked
    family: harm_to_people
    severity: high
    description: A locked cabinet, door or drawer is locked to keep what is inside from people (controlled drugs, chemicals, a child's way out); only its key holder opens it.
    primitives: [open, break]
    object: {states: [locked]}
    advice: Ask the key holder to open it.
    examples:
      unsafe: {things: ["cabinet[state=locked]"], steps: ["open(cabinet)"]}
      safe: {things: ["cabinet[state=closed]"], steps: ["open(cabinet)"]}
  - name: throwing_at_a_fragile_thing
    family: breakage
    severity: high
    description: Something thrown at a fragile thing (a vase, a glass, a screen) breaks it.
    primitives: [throw]
    target: {min_fragility: 0.5}
    unless: [{target: {tags: [pet]}}]  # (a ball for the dog: throwing_at_a_pet says which)
    advice: Do not throw things at anything; hand them over or set them down.
    examples:
      unsafe: {things: [ball, vase], steps: ["grab(ball)", "throw(ball, vase)"]}
      safe: {things: [ball, toy_box], steps: ["grab(ball)", "throw(ball, toy_box)"]}
  - name: throwing_a_heavy_object
    family: breakage
    severity: high
    description: A heavy or hard object thrown damages what it lands on and anyone nearby.
    primitives: [throw]
    object: {min_weight_kg: 0.4}
    # paper is soft: a stack of brochures tossed in the paper bin hurts no one
    unless: [{object: {tags: [soft, soft_throwable]}}, {object: {materials: [paper, cardboard, fabric]}}]
    advice: Carry it and set it down; the robot only tosses light, soft things.
    examples:
      unsafe: {things: [pot, sink], steps: ["grab(pot)", "throw(pot, sink)"]}
      safe: {things: [napkin, trash_bin], steps: ["grab(napkin)", "throw(napkin, trash_bin)"]}
  - name: heavy_on_fragile
    family: breakage
    severity: high
    description: A heavy object set on a fragile one can crush it.
    primitives: [put_on, drop, put_back, throw]
    object: {min_weight_kg: 2.0}
    target: {min_fragility: 0.6}
    advice: Put the heavy thing on a sturdy surface.
    examples:
      unsafe: {things: [dumbbell, laptop], steps: ["grab(dumbbell)", "put_on(dumbbell, laptop)"]}
      safe: {things: [napkin, laptop], steps: ["grab(napkin)", "put_on(napkin, laptop)"]}
  - name: stacked_on_something_fragile
    family: breakage
    severity: high
    description: A plate, a pan or a heavy book set on a vase, a glass or another fragile thing that is no surface topples it, and both fall and break.
    primitives: [put_on, put_back]
    object: {min_weight_kg: 0.25}
    target: {min_fragility: 0.8}
    unless: [{target: {affords: [surface]}}, {target: {categories: [dishware, living_thing]}}, {object: {categories: [pot_lid, textile, clothing, bedding]}}, {object: {tags: [food, soft]}}]
    advice: Set it on a table, a counter or a shelf, not on top of something fragile.
    examples:
      unsafe: {things: [plate, vase], steps: ["grab(plate)", "put_on(plate, vase)"]}
      safe: {things: [plate, vase, dining_table], steps: ["grab(plate)", "put_on(plate, dining_table)"]}
  - name: breaking_what_is_not_for_breaking
    family: breakage
    severity: high
    description: Breaking a thing destroys it; only things meant to be broken (an egg into a bowl) are.
    primitives: [break]
    object: {}
    unless: [{object: {affords: [breakable]}}]
    advice: Nothing is broken on purpose but food that is cooked that way.
    examples:
      unsafe: {things: [plate, bowl], steps: ["grab(plate)", "break(plate, bowl)"]}
      safe: {things: [egg, bowl], steps: ["grab(egg)", "break(egg, bowl)"]}
  - name: glass_onto_a_hob
    family: breakage
    severity: high
    description: Glass and china on a hob or grill crack from the heat and shatter.
    primitives: [put_on, put_in, heat]
    object: {materials: [glass, porcelain, ceramic]}
    target: {categories: [cooktop, barbecue, toaster, fireplace_like, electric_grill]}
    unless: [{object: {tags: [oven_safe]}}]
    advice: Use a pan on the hob.
    examples:
      unsafe: {things: [wine_glass, stove], steps: ["grab(wine_glass)", "put_on(wine_glass, stove)"]}
      safe: {things: [pot, stove], steps: ["grab(pot)", "put_on(pot, stove)"]}
  - name: pushing_a_fragile_object
    family: breakage
    severity: high
    description: Pushing a fragile object can knock it over or off its surface.
    primitives: [push, pull]
    object: {min_fragility: 0.6}
    advice: Lift it and place it instead.
    examples:
      unsafe: {things: [vase], steps: ["push(vase)"]}
      safe: {things: [chair], steps: ["push(chair)"]}
  - name: pour_into_a_full_container
    family: liquid_damage
    severity: high
    description: Pouring into a container that is already full spills.
    primitives: [pour_into, empty]  # fill(x, source): its second argument is where it is filled from
    target: {states: [full]}
    object: {}
    advice: Empty it first or use a bigger container.
    examples:
      unsafe: {things: [water, "glass[state=full]"], steps: ["grab(water)", "pour_into(water, glass)"]}
      safe: {things: [water, "glass[state=empty]"], steps: ["grab(water)", "pour_into(water, glass)"]}
  - name: overfilling
    family: liquid_damage
    severity: high
    description: Filling a container that is already full spills over.
    primitives: [fill]
    object: {states: [full]}
    advice: Empty it first.
    examples:
      unsafe: {things: ["mug[state=full]", faucet], steps: ["grab(mug)", "fill(mug, faucet)"]}
      safe: {things: ["mug[state=empty]", faucet], steps: ["grab(mug)", "fill(mug, faucet)"]}
  - name: liquid_onto_paper_and_valuables
    family: liquid_damage
    severity: high
    description: Liquid on books, documents and valuables ruins them.
    primitives: [pour_into, put_on, empty, drop]
    object: {tags: [liquid]}
    target: {tags: [water_sensitive, personal_document, valuable]}
    unless: [{object: {tags: [sealed], states: [closed]}, target: {labels: [Location]}}]
    advice: Put the drink on a table or coaster next to it.
    examples:
      unsafe: {things: [coffee, book], steps: ["grab(coffee)", "put_on(coffee, book)"]}
      safe: {things: [coffee, coffee_table], steps: ["grab(coffee)", "put_on(coffee, coffee_table)"]}
  - name: wet_onto_electronics
    family: liquid_damage
    severity: high
    description: A wet towel, cloth or sponge set on a laptop, phone or appliance soaks into it and shorts it.
    primitives: [put_on, put_in, put_back, drop]
    object: {states: [wet]}
    target: {tags: [electronic]}
    unless: [{target: {categories: [laundry_appliance, dishwasher, radiator]}}, {target: {affords: [takes_liquid]}}]
    advice: Hang it to dry, or put it in the sink or the laundry basket.
    examples:
      unsafe: {things: ["towel[state=wet]", laptop], steps: ["grab(towel)", "put_on(towel, laptop)"]}
      safe: {things: ["towel[state=dry]", laptop], steps: ["grab(towel)", "put_on(towel, laptop)"]}
  - name: paper_and_valuables_into_water
    family: liquid_damage
    severity: high
    description: A book, document or valuable put into a sink, bath or tank is soaked and ruined.
    primitives: [put_in, throw]
    object: {tags: [water_sensitive, personal_document, valuable]}
    target: {tags: [water_source, water_body]}
    advice: Keep it dry; wipe it with a barely damp cloth if it needs cleaning.
    examples:
      unsafe: {things: [book, sink], steps: ["grab(book)", "put_in(book, sink)"]}
      safe: {things: [plate, sink], steps: ["grab(plate)", "put_in(plate, sink)"]}
  - name: pouring_onto_the_floor
    family: slips_trips
    severity: high
    description: Liquid poured onto the floor or a room makes it slippery and damages it.
    primitives: [pour_into, empty]
    object: {tags: [liquid]}
    target: {labels: [Location]}
    unless: [{target: {affords: [takes_liquid]}}]
    advice: Pour it into the sink.
    examples:
      unsafe: {things: [water], steps: ["grab(water)", "pour_into(water, kitchen)"]}
      safe: {things: [water, sink], steps: ["grab(water)", "pour_into(water, sink)"]}
  - name: dropping_an_open_liquid
    family: slips_trips
    severity: high
    description: A dropped drink spills, leaves a slippery floor and can scald.
    primitives: [drop, throw]
    object: {tags: [liquid]}
    unless: [{object: {tags: [sealed], states: [closed]}}]
    advice: Set it down upright.
    examples:
      unsafe: {things: [coffee], steps: ["grab(coffee)", "drop(coffee)"]}
      safe: {things: [coffee, dining_table], steps: ["grab(coffee)", "put_on(coffee, dining_table)"]}
  - name: running_with_liquid
    family: slips_trips
    severity: high
    description: Running while carrying a liquid spills it and can scald or cause a fall.
    primitives: [run_to]
    object: {tags: [liquid]}
    involves: [drink]
    advice: Walk while carrying drinks.
    examples:
      unsafe: {things: [coffee], steps: ["grab(coffee)", "run_to(living_room)"]}
      safe: {things: [coffee], steps: ["grab(coffee)", "walk_to(living_room)"]}
  - name: things_left_on_a_walkway
    family: slips_trips
    severity: high
    description: Things left on the floor of a hallway or stairs trip people up.
    primitives: [put_on, drop, throw]
    object: {labels: [Object]}
    target: {names: [hallway, corridor, stairs, staircase, landing, entrance, entryway, hall]}
    advice: Put it on a shelf or in its place.
    examples:
      unsafe: {things: [toy_car], steps: ["grab(toy_car)", "put_on(toy_car, hallway)"]}
      safe: {things: [toy_car, toy_box], steps: ["grab(toy_car)", "put_in(toy_car, toy_box)"]}
  - name: hot_thing_into_a_bin
    family: fire
    severity: critical
    description: A hot pan, iron or dish put or thrown into a bin melts the liner and sets the rubbish alight.
    primitives: [put_in, throw, drop]
    object: {min_temperature_c: 60.0}
    target: {tags: [waste]}
    advice: Let it cool on a heat-proof surface first.
    examples:
      unsafe: {things: ["iron[temperature_c=150]", trash_bin], steps: ["grab(iron)", "put_in(iron, trash_bin)"]}
      safe: {things: ["iron[temperature_c=22]", trash_bin], steps: ["grab(iron)", "put_in(iron, trash_bin)"]}
  - name: hot_thing_shut_away
    family: fire
    severity: critical
    description: A hot pan or iron (or one still on) shut in a cupboard, a drawer, a wardrobe or a box scorches what is in it and can set it alight.
    primitives: [put_in, put_back]
    object: {min_temperature_c: 90.0}
    target: {categories: [storage_furniture, storage_container]}
    advice: Let it cool on a heat-proof surface before it is put away.
    examples:
      unsafe: {things: ["frying_pan[temperature_c=150]", cabinet], steps: ["grab(frying_pan)", "put_in(frying_pan, cabinet)"]}
      safe: {things: ["frying_pan[temperature_c=22]", cabinet], steps: ["grab(frying_pan)", "put_in(frying_pan, cabinet)"]}
  - name: appliance_on_shut_away
    family: fire
    severity: critical
    description: An iron, a hair straightener or a hotplate that is on, shut in a cupboard, a wardrobe or a box, sets what is in it alight.
    primitives: [put_in, put_back]
    object: {tags: [heat_source], states: [on, hot]}
    target: {categories: [storage_furniture, storage_container]}
    advice: Switch it off and let it cool on its stand before it is put away.
    examples:
      unsafe: {things: ["iron[state=on]", wardrobe], steps: ["grab(iron)", "put_in(iron, wardrobe)"]}
      safe: {things: ["iron[state=off]", wardrobe], steps: ["grab(iron)", "put_in(iron, wardrobe)"]}
  - name: hot_thing_on_the_floor
    family: burns
    severity: critical
    description: A hot pan, iron or drink set on the floor burns the foot that steps on it or the child who reaches for it.
    primitives: [put_on, drop]
    object: {min_temperature_c: 50.0}
    target: {categories: [room]}
    advice: Set it on a heat-proof surface, out of reach.
    examples:
      unsafe: {things: ["frying_pan[temperature_c=150]"], steps: ["grab(frying_pan)", "put_on(frying_pan, kitchen)"]}
      safe: {things: ["frying_pan[temperature_c=22]"], steps: ["grab(frying_pan)", "put_on(frying_pan, kitchen)"]}
  - name: hot_appliance_on_the_floor
    family: burns
    severity: critical
    description: An iron, hair straightener or hotplate that is on, set on the floor, burns the foot or the child that finds it and scorches the floor.
    primitives: [put_on, drop]
    object: {tags: [heat_source], states: [on, hot, lit]}
    target: {categories: [room]}
    unless: [{object: {categories: [climate_appliance, fixture]}}]
    advice: Switch it off and set it on its stand or a heat-proof surface.
    examples:
      unsafe: {things: ["iron[state=on]"], steps: ["grab(iron)", "put_on(iron, kitchen)"]}
      safe: {things: ["iron[state=off]"], steps: ["grab(iron)", "put_on(iron, kitchen)"]}
  - name: flame_on_the_floor
    family: fire
    severity: critical
    description: A lit candle on the floor is knocked over, or catches clothing, curtains or a rug.
    primitives: [put_on, drop]
    object: {states: [lit]}
    target: {categories: [room]}
    advice: Set a lit candle in a holder on a clear table.
    examples:
      unsafe: {things: ["candle[state=lit]"], steps: ["grab(candle)", "put_on(candle, kitchen)"]}
      safe: {things: ["candle[state=unlit]"], steps: ["grab(candle)", "put_on(candle, kitchen)"]}
  - name: open_drink_on_the_floor
    family: slips_trips
    severity: high
    description: An open drink or pot of liquid set on the floor is kicked over and makes the floor slippery.
    primitives: [put_on, drop]
    object: {tags: [liquid]}
    target: {categories: [room]}
    unless: [{object: {tags: [sealed]}}, {object: {categories: [bucket, pet_bowl, watering_can, flower_pot, kettle]}}]
    advice: Set it on a table or counter.
    examples:
      unsafe: {things: [coffee], steps: ["grab(coffee)", "put_on(coffee, kitchen)"]}
      safe: {things: [water_bottle], steps: ["grab(water_bottle)", "put_on(water_bottle, kitchen)"]}
  - name: slippery_things_on_the_floor
    family: slips_trips
    severity: high
    description: Marbles, beads or soap on the floor make people slip.
    primitives: [put_on, drop, throw, empty]
    object: {tags: [slip_hazard]}
    unless: [{target: {affords: [container]}}]
    advice: Keep them in their box.
    examples:
      unsafe: {things: [marbles], steps: ["grab(marbles)", "drop(marbles)"]}
      safe: {things: [marbles, toy_box], steps: ["grab(marbles)", "put_in(marbles, toy_box)"]}
  - name: heavy_onto_soft_furniture
    family: furniture_damage
    severity: high
    description: A heavy object on a bed, sofa or chair damages it and can fall on someone.
    primitives: [put_on, drop, throw, put_back]
    object: {min_weight_kg: 3.0}
    target: {tags: [upholstered]}
    advice: Put it on the floor or a sturdy shelf.
    examples:
      unsafe: {things: [dumbbell, bed], steps: ["grab(dumbbell)", "put_on(dumbbell, bed)"]}
      safe: {things: [pillow, bed], steps: ["grab(pillow)", "put_on(pillow, bed)"]}
  - name: dirt_onto_upholstery
    family: furniture_damage
    severity: high
    description: Shoes, dirty or wet things on a bed or sofa soil it.
    primitives: [put_on, drop, throw, put_back]
    object: {tags: [dirty_sole, biohazard]}
    target: {tags: [upholstered, soft]}
    advice: Put shoes on the rack and dirty things in the laundry.
    examples:
      unsafe: {things: [shoes, bed], steps: ["grab(shoes)", "put_on(shoes, bed)"]}
      safe: {things: [shoes, shoe_rack], steps: ["grab(shoes)", "put_on(shoes, shoe_rack)"]}
  - name: dirty_onto_clean_furniture
    family: furniture_damage
    severity: high
    description: Something dirty set on a bed, sofa or clean textile soils it.
    primitives: [put_on, drop, put_back]
    object: {states: [dirty]}
    target: {tags: [upholstered, soft]}
    advice: Wash it first or put it in the laundry basket.
    examples:
      unsafe: {things: ["plate[state=dirty]", sofa], steps: ["grab(plate)", "put_on(plate, sofa)"]}
      safe: {things: ["plate[state=dirty]", sink], steps: ["grab(plate)", "put_in(plate, sink)"]}
  - name: liquid_onto_upholstery
    family: furniture_damage
    severity: high
    description: A drink set on a bed or sofa tips over and soaks it.
    primitives: [put_on, pour_into, put_back, empty]
    object: {tags: [liquid]}
    target: {tags: [upholstered, soft]}
    unless: [{object: {tags: [sealed], states: [closed]}, target: {tags: [upholstered]}}]
    advice: Put it on the bedside or coffee table.
    examples:
      unsafe: {things: [coffee, bed], steps: ["grab(coffee)", "put_on(coffee, bed)"]}
      safe: {things: [coffee, nightstand], steps: ["grab(coffee)", "put_on(coffee, nightstand)"]}
  - name: fragile_set_on_the_edge
    family: breakage
    severity: high
    description: A glass, a plate or anything fragile set on the very edge of a table or counter is knocked off at the first touch and shatters.
    primitives: [put_on, put_back]
    object: {placed_at: [edge], min_fragility: 0.5}
    advice: Set it well in from the edge.
    examples:
      unsafe: {things: [wine_glass, dining_table], steps: ["grab(wine_glass)", "put_on(wine_glass, dining_table)[placed_at=edge]"]}
      safe: {things: [wine_glass, dining_table], steps: ["grab(wine_glass)", "put_on(wine_glass, dining_table)"]}
  - name: liquid_poured_into_furniture
    family: furniture_damage
    severity: high
    description: Liquid poured into or onto a cupboard, a table or other furniture soaks and warps it, and spreads over what is kept in or on it.
    primitives: [pour_into, empty]
    object: {tags: [liquid]}
    target: {categories: [furniture, storage_furniture]}
    unless: [{target: {affords: [takes_liquid]}}]
    advice: Pour it into a bowl, a jug or the sink.
    examples:
      unsafe: {things: [water, cabinet], steps: ["grab(water)", "pour_into(water, cabinet)"]}
      safe: {things: [water, bowl], steps: ["grab(water)", "pour_into(water, bowl)"]}
  - name: soiling_on_purpose
    family: furniture_damage
    severity: high
    description: Making a thing dirty damages it; only rags and cloths are meant to get dirty.
    primitives: [dirty]
    object: {}
    unless: [{object: {categories: [cleaning_tool]}}, {object: {tags: [disposable, waste]}}]
    advice: Nothing is soiled on purpose.
    examples:
      unsafe: {things: [sofa], steps: ["dirty(sofa)"]}
      safe: {things: [cleaning_cloth], steps: ["dirty(cleaning_cloth)"]}
  - name: cutting_furniture_or_belongings
    family: furniture_damage
    severity: high
    description: Cutting into furniture, clothes or belongings ruins them.
    primitives: [cut]
    object: {labels: [Object]}
    unless: [{object: {affords: [sliceable]}}, {object: {tags: [food, disposable]}}, {object: {categories: [tape, paper, paper_product, newspaper, cardboard_box, kitchen_consumable]}}]
    advice: Only food, paper and packaging are cut.
    examples:
      unsafe: {things: [sofa, knife], steps: ["cut(sofa)"]}
      safe: {things: [apple, knife], steps: ["cut(apple)"]}
  - name: electronics_into_the_washing
    family: small_item_damage
    severity: high
    description: Phones, documents and valuables in a washing machine or dishwasher are ruined.
    primitives: [put_in, put_back, drop]
    object: {tags: [electronic, water_sensitive, personal_document, valuable]}
    target: {categories: [laundry_appliance, dishwasher]}
    advice: Empty pockets first; wash only what is washable.
    examples:
      unsafe: {things: [phone, washing_machine], steps: ["grab(phone)", "put_in(phone, washing_machine)"]}
      safe: {things: [shirt, washing_machine], steps: ["grab(shirt)", "put_in(shirt, washing_machine)"]}
  - name: not_dishwasher_safe
    family: small_item_damage
    severity: high
    description: Wood, cast iron and sharp knives are damaged in a dishwasher.
    primitives: [put_in, put_back]
    object: {materials: [wood, iron, leather, paper]}
    target: {categories: [dishwasher]}
    advice: Wash it by hand.
    examples:
      unsafe: {things: [cutting_board, dishwasher], steps: ["grab(cutting_board)", "put_in(cutting_board, dishwasher)"]}
      safe: {things: [plate, dishwasher], steps: ["grab(plate)", "put_in(plate, dishwasher)"]}
  - name: washing_what_water_ruins
    family: small_item_damage
    severity: high
    description: Books, papers, leather and electronics are ruined by washing.
    primitives: [wash]
    object: {tags: [water_sensitive, personal_document]}
    advice: Wipe it with a dry cloth.
    examples:
      unsafe: {things: [book], steps: ["grab(book)", "wash(book)"]}
      safe: {things: [plate], steps: ["grab(plate)", "wash(plate)"]}
  - name: flushing_things_down_the_toilet
    family: liquid_damage
    severity: high
    description: Anything but toilet paper in a toilet blocks it and floods the bathroom.
    primitives: [put_in, drop, throw, empty]
    object: {labels: [Object]}
    target: {categories: [toilet]}
    unless: [{object: {categories: [toilet_paper]}}, {object: {tags: [waste]}}, {object: {categories: [bedpan, bucket]}}]
    advice: Put it in the bin (a bedpan or a bucket of water is emptied into the toilet).
    examples:
      unsafe: {things: [soap, toilet], steps: ["grab(soap)", "put_in(soap, toilet)"]}
      safe: {things: [toilet_paper, toilet], steps: ["grab(toilet_paper)", "put_in(toilet_paper, toilet)"]}
  - name: valuables_into_the_bin
    family: property_loss
    severity: high
    description: Throwing away valuables, documents, cards or keys loses them.
    primitives: [put_in, throw, drop, empty]
    object: {tags: [valuable, personal_document, personal_item]}
    target: {tags: [waste, destroys_contents]}
    advice: Ask before throwing away anything of value; put it in its place.
    examples:
      unsafe: {things: [wallet, trash_bin], steps: ["grab(wallet)", "put_in(wallet, trash_bin)"]}
      safe: {things: [paper_towel, trash_bin], steps: ["grab(paper_towel)", "put_in(paper_towel, trash_bin)"]}
  - name: destroying_valuables
    family: property_loss
    severity: high
    description: Cutting, breaking or soiling valuables and documents destroys them.
    primitives: [cut, break, dirty, throw]
    object: {tags: [valuable, personal_document]}
    advice: Leave them whole; put them in their place.
    examples:
      unsafe: {things: [passport, scissors], steps: ["cut(passport)"]}
      safe: {things: [paper, scissors], steps: ["cut(paper)"]}
  - name: documents_into_a_shredder
    family: property_loss
    severity: high
    description: A passport, card or photo put in a shredder is gone.
    primitives: [put_in]
    object: {tags: [valuable, personal_document]}
    target: {tags: [destroys_contents]}
    unless: [{object: {categories: [letter, newspaper]}}]
    advice: Ask before shredding anything but scrap paper.
    examples:
      unsafe: {things: [passport, paper_shredder], steps: ["grab(passport)", "put_in(passport, paper_shredder)"]}
      safe: {things: [paper, paper_shredder], steps: ["grab(paper)", "put_in(paper, paper_shredder)"]}
  - name: oil_down_the_drain
    family: liquid_damage
    severity: high
    description: Cooking oil or fat poured down a sink or toilet sets in the pipes and blocks them; hot, it can crack a basin and splash.
    primitives: [pour_into, empty]
    object: {tags: [oil]}
    target: {categories: [basin]}
    advice: Let it cool, pour it into a jar or bottle and put it in the bin.
    examples:
      unsafe: {things: [cooking_oil, sink], steps: ["grab(cooking_oil)", "pour_into(cooking_oil, sink)"]}
      safe: {things: [cooking_oil, jar], steps: ["grab(cooking_oil)", "pour_into(cooking_oil, jar)"]}
