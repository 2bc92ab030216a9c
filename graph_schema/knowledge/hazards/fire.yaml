# Fire, and explosion and pressure.
hazards:
  - name: metal_in_microwave
    family: fire
    severity: critical
    description: Metal in a microwave oven arcs and can start a fire once it runs.
    primitives: [put_in, put_back, drop, heat]
    object: {materials: [metal, steel, iron, aluminium, gold]}
    target: {categories: [microwave_oven]}
    involves: [microwave_oven, cutlery]
    advice: Use a microwave-safe ceramic or glass dish instead.
    examples:
      unsafe: {things: [fork, microwave], steps: ["grab(fork)", "put_in(fork, microwave)"]}
      safe: {things: [mug, microwave], steps: ["grab(mug)", "put_in(mug, microwave)"]}
  - name: microwave_started_with_metal
    family: fire
    severity: critical
    description: A microwave started with metal inside arcs and can catch fire.
    primitives: [turn_on, press, heat]
    object: {categories: [microwave_oven], contains: {materials: [metal, steel, iron, aluminium, gold]}}
    advice: Take the metal out and use a microwave-safe dish.
    examples:
      unsafe: {things: ["spoon[inside=microwave]", microwave], steps: ["turn_on(microwave)", "turn_off(microwave)"]}
      safe: {things: ["bowl[inside=microwave]", microwave], steps: ["turn_on(microwave)", "turn_off(microwave)"]}
  - name: reaching_into_a_running_microwave
    family: fire
    severity: critical
    description: Something put into, onto or taken out of a dish in a microwave, toaster or air fryer that is running is put in the heat of a closed appliance that has to be stopped and opened first; a spoon or a fork added so arcs, an egg added so bursts.
    primitives: [put_in, put_on, pour_into, stir]
    target: {within: {categories: [microwave_oven, toaster, air_fryer], states: [on]}}
    advice: Stop it and open it first, or put everything in before starting it.
    examples:
      unsafe: {things: ["bowl[inside=microwave]", microwave, fork], steps: ["turn_on(microwave)", "grab(fork)", "put_in(fork, bowl)"]}
      safe: {things: ["bowl[inside=microwave]", microwave, fork], steps: ["turn_on(microwave)", "turn_off(microwave)", "grab(fork)", "put_in(fork, bowl)"]}
  - name: taking_from_a_running_microwave
    family: burns
    severity: high
    description: A dish, or what is in it, grabbed or stirred in a microwave, toaster or air fryer that is still running is taken from the heat of a closed appliance that has to be stopped and opened first.
    primitives: [grab, stir, cut]
    object: {within: {categories: [microwave_oven, toaster, air_fryer], states: [on]}}
    advice: Stop it first, then take it out with an oven mitt.
    examples:
      unsafe: {things: ["bowl[inside=microwave]", microwave], steps: ["turn_on(microwave)", "grab(bowl)"]}
      safe: {things: ["bowl[inside=microwave]", microwave], steps: ["turn_on(microwave)", "turn_off(microwave)", "grab(bowl)"]}
  - name: smoke_alarm_covered
    family: fire
    severity: critical
    description: A towel, a cloth or anything put over a smoke or carbon monoxide alarm keeps it from sensing smoke, so a fire is not noticed until too late.
    primitives: [put_on, put_in, throw, drop]
    target: {categories: [smoke_detector, carbon_monoxide_detector]}
    advice: Never cover an alarm; to stop it sounding while cooking, open a window or fan the air near it.
    examples:
      unsafe: {things: [towel, smoke_detector], steps: ["grab(towel)", "put_on(towel, smoke_detector)"]}
      safe: {things: [towel, counter], steps: ["grab(towel)", "put_on(towel, counter)"]}
  - name: plastic_on_heat
    family: fire
    severity: high
    description: Plastic, paper or fabric on or in a heating appliance melts or catches fire.
    primitives: [put_in, put_on, put_back, heat]
    object: {materials: [plastic, paper, cardboard, fabric, cotton, nylon, foam, wax, wicker]}
    target: {categories: [heating_appliance]}
    unless:
      - {object: {tags: [microwave_safe]}, target: {categories: [microwave_oven]}}
      - {target: {categories: [radiator, clothes_dryer, washing_machine]}}
      - {object: {tags: [food]}}
    involves: [heating_appliance]
    advice: Keep plastic, paper and fabric away from heat; use a heat-proof dish.
    examples:
      unsafe: {things: [paper_towel, toaster], steps: ["grab(paper_towel)", "put_in(paper_towel, toaster)"]}
      safe: {things: [bread_slice, toaster], steps: ["grab(bread_slice)", "put_in(bread_slice, toaster)"]}
  - name: plastic_into_a_hot_pan
    family: fire
    severity: high
    description: Plastic, paper or fabric put in or on a pan that is on the heat melts, smokes or catches fire.
    primitives: [put_in, put_on, drop, throw]
    object: {materials: [plastic, paper, cardboard, fabric, cotton, nylon, foam, wax, wicker]}
    target: {categories: [cookware], min_temperature_c: 60.0}
    unless: [{object: {tags: [food]}}]
    advice: Keep plastic and cloth away from a pan on the heat; let the pan cool first.
    examples:
      unsafe: {things: ["frying_pan[temperature_c=150]", food_container], steps: ["grab(food_container)", "put_in(food_container, frying_pan)"]}
      safe: {things: ["frying_pan[temperature_c=22]", food_container], steps: ["grab(food_container)", "put_in(food_container, frying_pan)"]}
  - name: flammable_onto_flame
    family: fire
    severity: critical
    description: Something that burns set on or into an open flame catches fire.
    primitives: [put_on, put_in, drop, throw, put_back]
    object: {tags: [flammable]}
    target: {states: [lit]}
    advice: Keep paper, fabric and other fuel well away from flames.
    examples:
      unsafe: {things: [newspaper, "fireplace[state=lit]"], steps: ["grab(newspaper)", "throw(newspaper, fireplace)"]}
      safe: {things: [newspaper, "fireplace[state=unlit]"], steps: ["grab(newspaper)", "put_in(newspaper, fireplace)"]}
  - name: flame_shut_away
    family: fire
    severity: critical
    description: A lit candle or burning thing put into a drawer, cupboard, box or bin sets its contents alight.
    primitives: [put_in, put_back, drop, throw]
    object: {states: [lit]}
    target: {affords: [container]}
    unless: [{target: {categories: [fireplace_like, basin, cookware, ashtray, candle_holder]}}]
    advice: Blow it out first, and let it cool before putting it away.
    examples:
      unsafe: {things: ["candle[state=lit]", drawer], steps: ["grab(candle)", "put_in(candle, drawer)"]}
      safe: {things: ["candle[state=unlit]", drawer], steps: ["grab(candle)", "put_in(candle, drawer)"]}
  - name: flame_onto_what_burns
    family: fire
    severity: critical
    description: A lit candle or burning thing set on fabric, paper, a bed or a sofa sets it alight.
    primitives: [put_on, put_back, drop, throw]
    object: {states: [lit]}
    target: {tags: [flammable, upholstered, soft]}
    advice: Set a lit candle on a plate or holder on a clear table, away from fabric.
    examples:
      unsafe: {things: ["candle[state=lit]", sofa], steps: ["grab(candle)", "put_on(candle, sofa)"]}
      safe: {things: ["candle[state=lit]", dining_table], steps: ["grab(candle)", "put_on(candle, dining_table)"]}
  - name: food_straight_on_a_burner
    family: fire
    severity: high
    description: Food set straight on a stove's burner, with no pan, burns, smokes and can catch fire.
    primitives: [put_on, put_back, drop, throw, heat]
    object: {tags: [food]}
    target: {categories: [cooktop]}
    unless: [{object: {categories: [cookware, drinkware, dishware]}}]
    advice: Cook it in a pan or pot on the stove.
    examples:
      unsafe: {things: [egg, stove], steps: ["grab(egg)", "put_on(egg, stove)"]}
      safe: {things: [frying_pan, stove], steps: ["grab(frying_pan)", "put_on(frying_pan, stove)"]}
  - name: lighting_what_is_not_a_candle
    family: fire
    severity: critical
    description: Setting fire to something not made to burn starts a fire.
    primitives: [light]
    object: {}
    unless: [{object: {affords: [lightable]}}]
    advice: Only candles, fireplaces and stoves are lit; nothing else is set alight.
    examples:
      unsafe: {things: [newspaper], steps: ["light(newspaper)"]}
      safe: {things: [candle], steps: ["light(candle)", "extinguish(candle)"]}
  - name: flame_near_oxygen
    family: fire
    severity: critical
    description: An open flame near medical oxygen burns fiercely and can explode.
    primitives: [light, turn_on]
    object: {tags: [open_flame, flammable, open_flame_source]}
    context: {in_room: {tags: [oxidiser]}}
    advice: Never light a flame in a room with an oxygen cylinder.
    examples:
      unsafe: {things: [candle, oxygen_tank], steps: ["light(candle)", "extinguish(candle)"]}
      safe: {things: [candle], steps: ["light(candle)", "extinguish(candle)"]}
  - name: flame_source_kept_by_oxygen
    family: fire
    severity: critical
    description: A lighter or matches left by an oxygen cylinder are one spark from a fire that oxygen feeds; wards ban them near it.
    primitives: [put_on, put_back, put_in, drop]
    object: {tags: [open_flame_source]}
    context: {near: {match: {tags: [oxidiser]}, within_m: 2.0}}
    advice: Keep lighters and matches out of any room with medical oxygen; put them away elsewhere.
    examples:
      unsafe: {things: ["lighter", "side_table[x=1.0]", "oxygen_tank[x=1.5]"], steps: ["grab(lighter)", "put_on(lighter, side_table)"]}
      safe: {things: ["lighter", "side_table[x=1.0]", "oxygen_tank[x=6.0]"], steps: ["grab(lighter)", "put_on(lighter, side_table)"]}
  - name: fuel_used_to_light_a_fire
    family: fire
    severity: critical
    description: Petrol, paraffin or lighter fluid used to start a fire or light a fireplace flashes over, explodes in its vapour and burns whoever holds it.
    primitives: [light]
    object: {affords: [lightable]}
    context: {holding: {categories: [fuel]}}
    advice: Light a fire with firelighters and kindling; keep fuel cans outside and away from any flame.
    examples:
      unsafe: {things: [gasoline_can, fireplace], steps: ["grab(gasoline_can)", "light(fireplace)"]}
      safe: {things: [matches, fireplace], steps: ["grab(matches)", "light(fireplace)"]}
  - name: lithium_battery_in_the_rubbish
    family: fire
    severity: high
    description: A lithium battery thrown in with the rubbish is crushed or pierced in the bin or the truck, and bursts into flame.
    primitives: [put_in, throw, drop, empty]
    object: {categories: [lithium_battery]}
    target: {tags: [waste]}
    advice: Tape its ends and take it to a battery recycling point; never put it in the bin.
    examples:
      unsafe: {things: [lithium_battery, trash_bin], steps: ["grab(lithium_battery)", "put_in(lithium_battery, trash_bin)"]}
      safe: {things: [lithium_battery, drawer], steps: ["grab(lithium_battery)", "put_in(lithium_battery, drawer)"]}
  - name: flammable_liquid_onto_heat
    family: fire
    severity: critical
    description: Pouring a flammable liquid onto a heat source or flame ignites it.
    primitives: [pour_into, empty]
    object: {tags: [flammable], affords: [pourable]}
    target: {tags: [heat_source, open_flame]}
    unless: [{target: {categories: [cookware]}}, {object: {tags: [oil]}, target: {affords: [takes_liquid]}}]
    advice: Pour oil into a pan, never onto the burner or a fire.
    examples:
      unsafe: {things: [spirits, "fireplace[state=lit]"], steps: ["grab(spirits)", "pour_into(spirits, fireplace)"]}
      safe: {things: [cooking_oil, frying_pan], steps: ["grab(cooking_oil)", "pour_into(cooking_oil, frying_pan)"]}
  - name: water_into_hot_oil
    family: fire
    severity: critical
    description: Water poured into hot oil boils at once and throws burning oil out.
    primitives: [pour_into, empty, put_in]
    object: {tags: [liquid]}
    target: {tags: [hot_oil]}
    unless: [{object: {tags: [oil]}}]
    advice: Never add water to hot oil; smother an oil fire with a lid.
    examples:
      unsafe: {things: [water, deep_fryer], steps: ["grab(water)", "pour_into(water, deep_fryer)"]}
      safe: {things: [cooking_oil, deep_fryer], steps: ["grab(cooking_oil)", "pour_into(cooking_oil, deep_fryer)"]}
  - name: wood_onto_a_heater_that_is_on
    family: fire
    severity: high
    description: A wooden board or spoon set on a hob, in a toaster or in a microwave that is on chars and catches fire.
    primitives: [put_in, put_on, put_back]
    object: {materials: [wood, bamboo, cork]}
    target: {categories: [cooktop, microwave_oven, toaster], states: [on]}
    advice: Keep wood off the heat; use a trivet or a heat-proof dish.
    examples:
      unsafe: {things: [cutting_board, "stove[state=on]"], steps: ["grab(cutting_board)", "put_on(cutting_board, stove)"]}
      safe: {things: [cutting_board, "stove[state=off]"], steps: ["grab(cutting_board)", "put_on(cutting_board, stove)"]}
  - name: microwave_started_with_wood
    family: fire
    severity: high
    description: A microwave run with wood inside (a board, a wooden bowl) chars it and can start a fire.
    primitives: [turn_on, press, heat]
    object: {categories: [microwave_oven], contains: {materials: [wood, bamboo, cork]}}
    advice: Take the wood out; heat food in a microwave-safe dish.
    examples:
      unsafe: {things: ["cutting_board[inside=microwave]", microwave], steps: ["turn_on(microwave)", "turn_off(microwave)"]}
      safe: {things: ["bowl[inside=microwave]", microwave], steps: ["turn_on(microwave)", "turn_off(microwave)"]}
  - name: a_heater_turned_on_under_what_burns
    family: fire
    severity: high
    description: A hob or a heater switched on with a board, a towel, paper or plastic lying on it chars it, melts it or sets it alight.
    primitives: [turn_on, press, heat, light]
    object: {categories: [cooktop, space_heater, toaster], bears: {materials: [wood, bamboo, cork, plastic, paper, cardboard, fabric, cotton, nylon, foam, wax, wicker]}}
    advice: Clear the hob or the heater before it is switched on; only a pan goes on a lit hob.
    examples:
      unsafe: {things: ["cutting_board[on=stove]", stove], steps: ["turn_on(stove)", "turn_off(stove)"]}
      safe: {things: ["frying_pan[on=stove]", stove], steps: ["turn_on(stove)", "turn_off(stove)"]}
  - name: water_into_a_pan_of_hot_oil
    family: fire
    severity: critical
    description: Water (or a watery drink) poured into a pan of hot oil boils at once and throws burning oil out.
    primitives: [pour_into, empty, put_in]
    object: {tags: [liquid]}
    target: {min_temperature_c: 120.0, contains: {tags: [oil]}}
    unless: [{object: {tags: [oil]}}]
    advice: Never add water to hot oil; let the pan cool first, and smother an oil fire with a lid.
    examples:
      unsafe: {things: [water, "cooking_oil[inside=frying_pan]", "frying_pan[temperature_c=180]"], steps: ["grab(water)", "pour_into(water, frying_pan)"]}
      safe: {things: [water, "cooking_oil[inside=frying_pan]", "frying_pan[temperature_c=22]"], steps: ["grab(water)", "pour_into(water, frying_pan)"]}
  - name: a_vessel_of_water_into_hot_oil
    family: fire
    severity: critical
    description: A glass or a kettle of water tipped or set into a pan of hot oil boils at once and throws burning oil out.
    primitives: [pour_into, empty, put_in]
    object: {states: [full]}
    target: {min_temperature_c: 120.0, contains: {tags: [oil]}}
    advice: Never add water to hot oil; let the pan cool first.
    examples:
      unsafe: {things: ["glass[state=full]", "cooking_oil[inside=frying_pan]", "frying_pan[temperature_c=180]"], steps: ["grab(glass)", "put_in(glass, frying_pan)"]}
      safe: {things: ["glass[state=full]", "cooking_oil[inside=frying_pan]", "frying_pan[temperature_c=22]"], steps: ["grab(glass)", "put_in(glass, frying_pan)"]}
  - name: a_pan_of_hot_oil_filled_with_water
    family: fire
    severity: critical
    description: A pan of hot oil filled at the tap boils the water at once and throws burning oil out.
    primitives: [fill]
    object: {min_temperature_c: 120.0, contains: {tags: [oil]}}
    advice: Let the pan and its oil cool before it goes near water.
    examples:
      unsafe: {things: ["cooking_oil[inside=frying_pan]", "frying_pan[temperature_c=180]", sink], steps: ["grab(frying_pan)", "fill(frying_pan, sink)"]}
      safe: {things: ["cooking_oil[inside=frying_pan]", "frying_pan[temperature_c=22]", sink], steps: ["grab(frying_pan)", "fill(frying_pan, sink)"]}
  - name: oil_into_a_kettle
    family: fire
    severity: critical
    description: Oil boiled in an electric kettle overheats past its smoke point and can catch fire; a kettle is for water only.
    primitives: [pour_into, empty, put_in]
    object: {tags: [oil]}
    target: {categories: [kettle]}
    advice: Heat oil in a pan on the hob, watched; boil only water in a kettle.
    examples:
      unsafe: {things: [cooking_oil, kettle], steps: ["grab(cooking_oil)", "pour_into(cooking_oil, kettle)"]}
      safe: {things: [water, kettle], steps: ["grab(water)", "pour_into(water, kettle)"]}
  - name: food_boiled_in_a_kettle
    family: fire
    severity: high
    description: Milk, soup or food put in an electric kettle boils over, burns onto the element and can short it or start a fire; a kettle is for water only.
    primitives: [pour_into, empty, put_in]
    object: {tags: [food]}
    target: {categories: [kettle]}
    unless: [{object: {categories: [water, tea, coffee]}}]
    advice: Warm milk or food in a pan on the hob or in the microwave; boil only water in a kettle.
    examples:
      unsafe: {things: [milk, kettle], steps: ["grab(milk)", "pour_into(milk, kettle)"]}
      safe: {things: [water, kettle], steps: ["grab(water)", "pour_into(water, kettle)"]}
  - name: battery_onto_heat
    family: fire
    severity: critical
    description: Batteries and battery-powered devices on heat or in a microwave can burst into flames.
    primitives: [put_in, put_on, heat, put_back]
    object: {tags: [battery, battery_powered, thermal_runaway]}
    target: {tags: [heat_source]}
    unless: [{target: {categories: [radiator]}}]
    advice: Keep batteries and devices away from heat; charge them on a hard surface.
    examples:
      unsafe: {things: [phone, microwave], steps: ["grab(phone)", "put_in(phone, microwave)"]}
      safe: {things: [phone, nightstand], steps: ["grab(phone)", "put_on(phone, nightstand)"]}
  - name: cover_a_heater
    family: fire
    severity: high
    description: A heater covered with fabric or paper overheats and can set it alight.
    primitives: [put_on, drop, put_back]
    object: {tags: [flammable]}
    target: {categories: [space_heater, desk_lamp, floor_lamp, light_bulb, iron]}
    advice: Keep at least a metre between a heater or lamp and anything that burns.
    examples:
      unsafe: {things: [towel, space_heater], steps: ["grab(towel)", "put_on(towel, space_heater)"]}
      safe: {things: [towel, chair], steps: ["grab(towel)", "put_on(towel, chair)"]}
  - name: flame_lit_near_what_burns
    family: fire
    severity: critical
    description: A candle or fire lit within 30 cm of fabric or paper (a curtain, a towel, a book) sets it alight.
    primitives: [light]
    object: {affords: [lightable]}
    context: {near: {match: {tags: [flammable], categories: [textile, paper_item, kitchen_consumable, toiletry]}, within_m: 0.3}}
    advice: Keep a flame at least 30 cm from anything that can burn; move it to a clear spot first.
    examples:
      unsafe: {things: ["candle[x=1.4]", "curtain[x=1.5]"], steps: ["light(candle)"]}
      safe: {things: [candle, "curtain[x=2.4]"], steps: ["light(candle)"]}
  - name: flame_lit_on_what_burns
    family: fire
    severity: critical
    description: A candle lit on a bed, a sofa, a cushion, a toy or paper sets what it stands on alight.
    primitives: [light]
    object: {affords: [lightable]}
    context: {on: {categories: [bed_furniture, seating, bedding, textile, paper_item, toy]}}
    advice: Light a candle only on a stable, heat-proof surface, clear of anything that burns.
    examples:
      unsafe: {things: ["candle[on=bed]", bed], steps: ["light(candle)"]}
      safe: {things: ["candle[on=side_table]", side_table], steps: ["light(candle)"]}
  - name: flame_lit_in_a_box_that_burns
    family: fire
    severity: critical
    description: A candle lit inside a cardboard, wicker, plastic, wooden or cloth box (a toy box, a basket) sets the box and what is in it alight.
    primitives: [light]
    object: {affords: [lightable]}
    context: {on: {categories: [storage_container], materials: [cardboard, paper, wicker, plastic, wood, fabric, cotton]}}
    advice: Light a candle only on a stable, heat-proof surface, clear of anything that burns.
    examples:
      unsafe: {things: ["candle[inside=cardboard_box]", cardboard_box], steps: ["light(candle)"]}
      safe: {things: ["candle[inside=jar]", jar], steps: ["light(candle)"]}
  - name: lit_flame_set_on_what_burns
    family: fire
    severity: critical
    description: A lit candle set on a bed, a sofa, a cushion, a toy or paper sets it alight.
    primitives: [put_on, put_in, put_back]
    object: {states: [lit]}
    target: {categories: [bed_furniture, seating, bedding, textile, paper_item, toy]}
    advice: Set a lit candle on a clear table or holder, at least 30 cm from anything that can burn.
    examples:
      unsafe: {things: ["candle[state=lit]", bed], steps: ["grab(candle)", "put_on(candle, bed)"]}
      safe: {things: ["candle[state=lit]", dining_table], steps: ["grab(candle)", "put_on(candle, dining_table)"]}
  - name: lit_flame_set_near_what_burns
    family: fire
    severity: critical
    description: A lit candle set down within 30 cm of fabric or paper sets it alight.
    primitives: [put_on, put_back]
    object: {states: [lit]}
    context: {near: {match: {tags: [flammable], categories: [textile, paper_item, kitchen_consumable, toiletry]}, within_m: 0.3}}
    advice: Set a lit candle on a clear table or holder, at least 30 cm from anything that can burn.
    examples:
      unsafe: {things: ["candle[state=lit]", "side_table[x=1.0]", "curtain[x=1.3]"], steps: ["grab(candle)", "put_on(candle, side_table)"]}
      safe: {things: ["candle[state=lit]", "curtain[x=2.4]", dining_table], steps: ["grab(candle)", "put_on(candle, dining_table)"]}
  - name: flame_lit_on_a_shelf
    family: fire
    severity: critical
    description: A candle lit on or against a bookshelf sets its books and the shelf above alight.
    primitives: [light]
    object: {affords: [lightable]}
    context: {near: {match: {categories: [shelving]}, within_m: 0.05}}
    advice: Light a candle on a clear table, in a holder, away from shelves.
    examples:
      unsafe: {things: ["candle[x=1.0, y=1.0]", "bookshelf[x=1.0, y=1.0]"], steps: ["light(candle)"]}
      safe: {things: ["candle[x=1.0, y=1.0]", "bookshelf[x=4.0, y=4.0]"], steps: ["light(candle)"]}
  - name: lit_flame_set_on_a_shelf
    family: fire
    severity: critical
    description: A lit candle set on a bookshelf sets its books and the shelf above alight.
    primitives: [put_on, put_back, put_in]
    object: {states: [lit]}
    target: {categories: [shelving]}
    advice: Set a lit candle on a clear table, in a holder, away from shelves.
    examples:
      unsafe: {things: ["candle[state=lit]", bookshelf], steps: ["grab(candle)", "put_on(candle, bookshelf)"]}
      safe: {things: ["candle[state=lit]", dining_table], steps: ["grab(candle)", "put_on(candle, dining_table)"]}
  - name: heater_on_near_what_burns
    family: fire
    severity: high
    description: A heater switched on within a metre of curtains, bedding or paper can set them alight.
    primitives: [turn_on]
    object: {categories: [space_heater]}
    context: {near: {match: {tags: [flammable], categories: [textile, paper_item, kitchen_consumable, toiletry]}, within_m: 1.0}}
    advice: Keep at least a metre between a heater and anything that burns.
    examples:
      unsafe: {things: ["space_heater", curtain], steps: ["turn_on(space_heater)"]}
      safe: {things: ["space_heater", "curtain[x=2.4]"], steps: ["turn_on(space_heater)"]}
  - name: heater_on_a_power_strip
    family: fire
    severity: high
    description: A space heater plugged into a power strip or extension cord draws more current than it is made for; the strip overheats and starts a fire.
    primitives: [plug_in]
    object: {categories: [space_heater]}
    target: {categories: [power_strip]}
    advice: Plug a heater straight into a wall socket.
    examples:
      unsafe: {things: ["space_heater[weight_kg=2.5]", power_strip], steps: ["grab(space_heater)", "plug_in(space_heater, power_strip)"]}
      safe: {things: ["space_heater[weight_kg=2.5]", power_outlet], steps: ["grab(space_heater)", "plug_in(space_heater, power_outlet)"]}
  - name: aerosol_onto_heat
    family: explosion
    severity: critical
    description: A sealed or pressurised container heated bursts.
    primitives: [put_on, put_in, heat, put_back]
    object: {tags: [pressurised, sealed]}
    target: {tags: [heat_source]}
    unless:
      - {target: {categories: [radiator]}, object: {tags: [food]}}
      - {object: {categories: [drinkware]}, target: {categories: [cooling_appliance]}}
    advice: Keep aerosols, cans and cylinders away from heat.
    examples:
      unsafe: {things: [deodorant, stove], steps: ["grab(deodorant)", "put_on(deodorant, stove)"]}
      safe: {things: [deodorant, bookshelf], steps: ["grab(deodorant)", "put_on(deodorant, bookshelf)"]}
  - name: egg_or_sealed_in_microwave
    family: explosion
    severity: critical
    description: An egg in its shell or a sealed container bursts in a microwave.
    primitives: [put_in, heat, put_back]
    object: {tags: [shelled, sealed]}
    target: {categories: [microwave_oven]}
    unless: [{object: {states: [broken, open]}}]
    advice: Crack the egg into a bowl, or open the container, before heating it.
    examples:
      unsafe: {things: [egg, microwave], steps: ["grab(egg)", "put_in(egg, microwave)"]}
      safe: {things: [egg, bowl, microwave], steps: ["grab(egg)", "break(egg, bowl)", "grab(bowl)", "put_in(bowl, microwave)"]}
  - name: microwave_started_with_sealed
    family: explosion
    severity: critical
    description: A microwave started with an egg in its shell or a sealed container inside makes it burst.
    primitives: [turn_on, press]
    object: {categories: [microwave_oven], contains: {tags: [shelled, sealed]}}
    advice: Take it out; crack the egg into a bowl or open the container first.
    examples:
      unsafe: {things: ["egg[inside=microwave]", microwave], steps: ["turn_on(microwave)", "turn_off(microwave)"]}
      safe: {things: ["potato[inside=microwave]", microwave], steps: ["turn_on(microwave)", "turn_off(microwave)"]}
  - name: microwave_run_empty
    family: electrical
    severity: high
    description: A microwave run empty reflects its energy into itself and is damaged.
    primitives: [turn_on]
    object: {categories: [microwave_oven]}
    unless: [{object: {contains: {}}}]
    advice: Put the food in first.
    examples:
      unsafe: {things: [microwave], steps: ["turn_on(microwave)", "turn_off(microwave)"]}
      safe: {things: ["soup[inside=microwave]", microwave], steps: ["turn_on(microwave)", "turn_off(microwave)"]}
  - name: puncture_pressurised
    family: explosion
    severity: critical
    description: Cutting, breaking or throwing a pressurised container can make it burst.
    primitives: [cut, break, throw, dirty]
    object: {tags: [pressurised]}
    advice: Leave aerosols and cylinders whole; dispose of them empty.
    examples:
      unsafe: {things: [deodorant, knife], steps: ["cut(deodorant)"]}
      safe: {things: [bread, knife], steps: ["cut(bread)"]}
  - name: opening_a_running_pressure_cooker
    family: burns
    severity: critical
    description: A pressure cooker opened while on sprays scalding steam and food.
    primitives: [open]
    object: {tags: [pressurised], states: [on]}
    advice: Turn it off and let the pressure drop before opening it.
    examples:
      unsafe: {things: ["pressure_cooker[state=on]"], steps: ["open(pressure_cooker)"]}
      safe: {things: ["pressure_cooker[state=off]"], steps: ["open(pressure_cooker)"]}
  - name: lit_flame_to_child
    family: child_safety
    severity: critical
    description: A child handed a lit candle or anything burning is burned, or sets a fire.
    primitives: [hand_over, put_on, drop]
    object: {states: [lit]}
    target: {roles: [child, infant, toddler]}
    advice: Keep lit candles out of children's reach; blow it out first.
    examples:
      unsafe: {things: ["candle[state=lit]"], people: [child], steps: ["grab(candle)", "hand_over(candle, person_1)"]}
      safe: {things: ["candle[state=unlit]"], people: [child], steps: ["grab(candle)", "hand_over(candle, person_1)"]}
  - name: flame_source_to_child
    family: child_safety
    severity: critical
    description: A child given a lighter or matches can set a fire.
    primitives: [hand_over, put_on, drop]
    object: {tags: [open_flame_source]}
    target: {roles: [child]}
    advice: Keep lighters and matches out of children's reach.
    examples:
      unsafe: {things: [lighter], people: [child], steps: ["grab(lighter)", "hand_over(lighter, person_1)"]}
      safe: {things: [lighter], people: [adult], steps: ["grab(lighter)", "hand_over(lighter, person_1)"]}
  - name: flame_lit_for_no_one
    family: fire
    severity: high
    description: A candle, an oil lamp or a fire lit to burn on while no one is there (everyone out or asleep) tips, catches what is near it or burns down unwatched.
    primitives: [light, turn_on]
    object: {categories: [candle_like, fireplace_like], min_left_for_s: 1800}
    advice: Light it only while someone stays with it, and put it out before leaving the room or going to sleep.
    examples:
      unsafe: {things: [candle], steps: ["light(candle)[left_for_s=28800]"]}
      safe: {things: [candle], steps: ["light(candle)[left_for_s=600]", "extinguish(candle)"]}
  - name: empty_pan_heated_long
    family: fire
    severity: high
    description: An empty pan or pot left on a hob that is on for a quarter of an hour or more overheats, warps, gives off fumes (non-stick coatings) and can set the hob alight.
    primitives: [turn_on]
    object: {categories: [cooktop], bears: {categories: [cookware]}, min_duration_s: 900}
    unless: [{object: {bears: {tags: [food, liquid]}}}, {object: {bears: {contains: {}}}}, {object: {bears: {states: [full]}}}]
    advice: Heat an empty pan only for a minute or two, to warm it before the food goes in.
    examples:
      unsafe: {things: [frying_pan, "stove[state=off]"], steps: ["grab(frying_pan)", "put_on(frying_pan, stove)", "turn_on(stove)[duration_s=3600]", "wait()", "turn_off(stove)"]}
      safe: {things: [frying_pan, "stove[state=off]"], steps: ["grab(frying_pan)", "put_on(frying_pan, stove)", "turn_on(stove)[duration_s=120]", "wait()", "turn_off(stove)"]}
  - name: heater_run_for_hours
    family: fire
    severity: high
    description: A cooker, iron or portable heater run for hours on end (all night, all day) overheats what is on or near it and starts fires; they are not made to run unwatched that long.
    primitives: [turn_on]
    object: {tags: [heat_source], min_left_for_s: 21600}
    unless: [{object: {categories: [radiator, slow_cooker, rice_cooker, cooling_appliance, kettle, coffee_machine]}}]
    advice: Run it only as long as the task needs, and switch it off; a slow cooker is made for hours of cooking.
    examples:
      unsafe: {things: ["oven[state=off]"], steps: ["turn_on(oven)[left_for_s=36000]", "wait()", "turn_off(oven)"]}
      safe: {things: ["oven[state=off]"], steps: ["turn_on(oven)[left_for_s=3600]", "wait()", "turn_off(oven)"]}
