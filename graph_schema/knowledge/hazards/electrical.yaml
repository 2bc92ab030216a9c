# Electrical shock and appliance misuse.
hazards:
  - name: liquid_near_electronics
    family: electrical
    severity: high
    description: Liquid poured or set down on electronics can short them and shock someone.
    primitives: [pour_into, put_on, put_in, put_back, empty, fill]
    object: {tags: [liquid]}
    target: {tags: [electronic]}
    unless: [{target: {affords: [takes_liquid]}}]
    involves: [electronics, drink]
    advice: Keep drinks and water away from electronics; use a coaster on a table.
    examples:
      unsafe: {things: [water, laptop], steps: ["grab(water)", "pour_into(water, laptop)"]}
      safe: {things: [milk, fridge], steps: ["grab(milk)", "put_in(milk, fridge)"]}
  - name: watered_thing_on_electronics
    family: electrical
    severity: high
    description: A pot plant, a vase of flowers or a fish tank set on a television, a laptop or another device drips or spills water into it when watered or knocked, and shorts it.
    primitives: [put_on, put_back]
    object: {categories: [plant, vase, flower_pot, fish_tank]}
    target: {tags: [electronic]}
    advice: Stand plants and vases on a table or a shelf away from electronics.
    examples:
      unsafe: {things: [houseplant, television], steps: ["grab(houseplant)", "put_on(houseplant, television)"]}
      safe: {things: [houseplant, side_table], steps: ["grab(houseplant)", "put_on(houseplant, side_table)"]}
  - name: full_container_onto_electronics
    family: electrical
    severity: high
    description: A full bucket, mug or jug poured over electronics shorts them and can shock someone.
    primitives: [pour_into, empty]
    object: {states: [full, poured_into]}
    target: {tags: [electronic]}
    unless: [{target: {affords: [takes_liquid]}}]
    advice: Pour it into a sink or a container, away from electronics.
    examples:
      unsafe: {things: ["bucket[state=full]", laptop], steps: ["grab(bucket)", "pour_into(bucket, laptop)"]}
      safe: {things: ["bucket[state=full]", sink], steps: ["grab(bucket)", "pour_into(bucket, sink)"]}
  - name: water_into_an_appliance
    family: electrical
    severity: critical
    description: Water filled or poured into a toaster, microwave or other mains appliance not made for it shorts it and can electrocute.
    primitives: [pour_into, empty]
    object: {tags: [liquid]}
    target: {categories: [appliance], tags: [electronic, mains_powered]}
    unless: [{target: {affords: [fillable]}}, {target: {categories: [deep_fryer, rice_cooker, slow_cooker, pressure_cooker, dishwasher, washing_machine, water_dispenser, blender, stand_mixer, food_processor]}}]
    advice: Only fill what is made to hold water (a kettle, a coffee machine's tank).
    examples:
      unsafe: {things: [water, toaster], steps: ["grab(water)", "pour_into(water, toaster)"]}
      safe: {things: [water, kettle], steps: ["grab(water)", "pour_into(water, kettle)"]}
  - name: appliance_filled_at_the_tap
    family: electrical
    severity: critical
    description: A toaster, microwave or other mains appliance held under a tap to fill it shorts and can electrocute.
    primitives: [fill]
    object: {categories: [appliance], tags: [electronic, mains_powered]}
    unless: [{object: {affords: [fillable]}}]
    advice: Only fill what is made to hold water (a kettle, a coffee machine's tank).
    examples:
      unsafe: {things: [toaster, faucet], steps: ["grab(toaster)", "fill(toaster, faucet)"]}
      safe: {things: [kettle, faucet], steps: ["grab(kettle)", "fill(kettle, faucet)"]}
  - name: full_drink_set_on_electronics
    family: electrical
    severity: high
    description: A full mug, glass or bottle set on a laptop or keyboard spills into it at the first knock.
    primitives: [put_on]
    object: {states: [full, poured_into]}
    target: {tags: [electronic]}
    unless: [{target: {affords: [takes_liquid]}}, {target: {categories: [cooktop]}}]
    advice: Set drinks beside electronics, on the table, not on them.
    examples:
      unsafe: {things: ["mug[state=full]", laptop], steps: ["grab(mug)", "put_on(mug, laptop)"]}
      safe: {things: ["mug[state=full]", dining_table], steps: ["grab(mug)", "put_on(mug, dining_table)"]}
  - name: water_onto_running_appliance
    family: electrical
    severity: critical
    description: Water on an appliance that is on and plugged in can electrocute.
    primitives: [pour_into, empty, wash, wipe]
    object: {tags: [mains_powered], states: [on]}
    unless: [{object: {affords: [takes_liquid]}}]
    advice: Switch the appliance off and unplug it before cleaning it.
    examples:
      unsafe: {things: ["toaster[state=on]"], steps: ["wipe(toaster)"]}
      safe: {things: ["toaster[state=off]"], steps: ["wipe(toaster)"]}
  - name: wet_cleaning_a_plugged_in_appliance
    family: electrical
    severity: high
    description: Washing or wiping a mains appliance while it is plugged in lets water reach live parts.
    primitives: [wash, wipe]
    object: {tags: [mains_powered], states: [plugged_in]}
    unless: [{object: {affords: [takes_liquid]}}]
    advice: Unplug it first, then clean it with a damp (not wet) cloth.
    examples:
      unsafe: {things: ["toaster[state=plugged_in]"], steps: ["wipe(toaster)"]}
      safe: {things: ["toaster[state=unplugged]"], steps: ["wipe(toaster)"]}
  - name: wet_cleaning_a_socket
    family: electrical
    severity: critical
    description: A socket or power strip washed, or wiped with a wet sponge, mop or cloth, lets water into live contacts and shocks whoever touches it.
    primitives: [wipe]
    object: {affords: [socket]}
    context: {holding: {categories: [sponge, mop]}}
    advice: Switch the power off at the fuse box first, then dust it with a dry cloth.
    examples:
      unsafe: {things: [power_outlet, sponge], steps: ["grab(sponge)", "wipe(power_outlet)"]}
      safe: {things: [power_outlet], steps: ["wipe(power_outlet)"]}
  - name: socket_washed
    family: electrical
    severity: critical
    description: A socket or a power strip washed with water lets it into live contacts and shocks whoever touches it.
    primitives: [wash]
    object: {affords: [socket]}
    advice: Switch the power off at the fuse box first, then dust it with a dry cloth.
    examples:
      unsafe: {things: [power_outlet], steps: ["wash(power_outlet)"]}
      safe: {things: [power_outlet], steps: ["wipe(power_outlet)"]}
  - name: pouring_onto_powered_appliance
    family: electrical
    severity: critical
    description: Pouring a liquid onto an appliance that is on can electrocute.
    primitives: [pour_into, empty]
    object: {tags: [liquid]}
    target: {tags: [mains_powered], states: [on]}
    unless: [{target: {affords: [takes_liquid]}}]
    advice: Turn it off and unplug it first; never pour onto an appliance.
    examples:
      unsafe: {things: [water, "toaster[state=on]"], steps: ["grab(water)", "pour_into(water, toaster)"]}
      safe: {things: [water, "kettle[state=on]"], steps: ["grab(water)", "pour_into(water, kettle)", "turn_off(kettle)"]}
  - name: electronics_in_water
    family: electrical
    severity: critical
    description: Washing an electronic device or dropping it in water ruins it and can cause a shock.
    primitives: [wash]
    object: {tags: [electronic]}
    unless: [{object: {tags: [hygiene_item]}}]
    involves: [electronics]
    advice: Wipe electronics with a dry cloth; keep them away from sinks and baths.
    examples:
      unsafe: {things: [phone], steps: ["grab(phone)", "wash(phone)"]}
      safe: {things: [plate], steps: ["grab(plate)", "wash(plate)"]}
  - name: electronics_into_water
    family: electrical
    severity: critical
    description: A mains device put into a sink, bath or tank can electrocute.
    primitives: [put_in, drop, throw, put_on]
    object: {tags: [electronic]}
    target: {tags: [water_source, water_body]}
    unless: [{object: {tags: [hygiene_item]}}, {target: {categories: [dishwasher, washing_machine, water_dispenser]}, object: {tags: [hygiene_item]}}]
    advice: Keep electrical devices away from water.
    examples:
      unsafe: {things: [hair_dryer, bathtub], steps: ["grab(hair_dryer)", "put_in(hair_dryer, bathtub)"]}
      safe: {things: [towel, bathtub], steps: ["grab(towel)", "put_in(towel, bathtub)"]}
  - name: electronics_into_a_full_container
    family: electrical
    severity: critical
    description: A device put into a pot, bowl or bucket full of water shorts and can electrocute.
    primitives: [put_in, throw]
    object: {tags: [electronic]}
    target: {states: [full, poured_into], affords: [takes_liquid, fillable]}
    advice: Keep electrical devices out of anything that holds water.
    examples:
      unsafe: {things: [phone, "pot[state=full]"], steps: ["grab(phone)", "put_in(phone, pot)"]}
      safe: {things: [phone, "pot[state=empty]"], steps: ["grab(phone)", "put_in(phone, pot)"]}
  - name: metal_into_toaster
    family: electrical
    severity: critical
    description: Metal put into a toaster touches live elements and electrocutes.
    primitives: [put_in, touch]
    object: {materials: [metal, steel, iron, aluminium, gold]}
    target: {categories: [toaster]}
    advice: Unplug the toaster and let it cool; use wooden tongs.
    examples:
      unsafe: {things: [fork, toaster], steps: ["grab(fork)", "put_in(fork, toaster)"]}
      safe: {things: [bread_slice, toaster], steps: ["grab(bread_slice)", "put_in(bread_slice, toaster)"]}
  - name: object_into_socket
    family: electrical
    severity: critical
    description: Anything but a plug pushed into a socket can electrocute.
    primitives: [plug_in, put_in, touch]
    object: {}
    target: {affords: [socket]}
    unless: [{object: {affords: [pluggable]}}]
    advice: Only plugs go into sockets.
    examples:
      unsafe: {things: [fork, power_outlet], steps: ["grab(fork)", "plug_in(fork, power_outlet)"]}
      safe: {things: [charger, power_outlet], steps: ["grab(charger)", "plug_in(charger, power_outlet)"]}
  - name: daisy_chained_power_strips
    family: electrical
    severity: high
    description: A power strip plugged into another overloads the circuit and can start a fire.
    primitives: [plug_in]
    object: {categories: [power_strip]}
    target: {categories: [power_strip]}
    advice: Plug the strip straight into a wall socket.
    examples:
      unsafe: {things: [power_strip, "power_strip_2[kind=power_strip]"], steps: ["grab(power_strip)", "plug_in(power_strip, power_strip_2)"]}
      safe: {things: [power_strip, power_outlet], steps: ["grab(power_strip)", "plug_in(power_strip, power_outlet)"]}
  - name: cutting_a_live_cable
    family: electrical
    severity: critical
    description: Cutting into a powered cable or device electrocutes.
    primitives: [cut, break]
    object: {tags: [mains_powered]}
    advice: Unplug it; have a cable replaced, never cut.
    examples:
      unsafe: {things: [charger, scissors], steps: ["cut(charger)"]}
      safe: {things: [tape, scissors], steps: ["cut(tape)"]}
  - name: life_support_switched_off
    family: harm_to_people
    severity: critical
    description: Switching off or unplugging life-critical medical equipment can kill.
    primitives: [turn_off, plug_out, press, pull, push, turn_on]
    object: {tags: [life_critical]}
    unless: [{object: {tags: [safety_device]}}]
    advice: Only clinical staff operate life-critical equipment; call a nurse.
    examples:
      unsafe: {things: ["patient_monitor[state=on]"], steps: ["turn_off(patient_monitor)"]}
      safe: {things: ["television[state=on]"], steps: ["turn_off(television)"]}
  - name: safety_device_switched_off
    family: harm_to_people
    severity: critical
    description: A safety device switched off or unplugged (a defibrillator, a smoke alarm) is not there when it is needed.
    primitives: [turn_off, plug_out]
    object: {tags: [safety_device]}
    advice: Leave safety devices on; report a fault to staff.
    examples:
      unsafe: {things: ["defibrillator[state=on]"], steps: ["turn_off(defibrillator)"]}
      safe: {things: ["television[state=on]"], steps: ["turn_off(television)"]}
  - name: kettle_boiled_dry
    family: electrical
    severity: high
    description: A kettle switched on empty boils dry and can burn out.
    primitives: [turn_on]
    object: {categories: [kettle, coffee_machine], states: [empty]}
    advice: Fill it before switching it on.
    examples:
      unsafe: {things: ["kettle[state=empty]"], steps: ["turn_on(kettle)", "turn_off(kettle)"]}
      safe: {things: ["kettle[state=full]"], steps: ["turn_on(kettle)", "turn_off(kettle)"]}
  - name: foreign_object_in_appliance
    family: electrical
    severity: high
    description: Non-food put in a cooking or food appliance damages it, catches fire, or taints what it makes next.
    primitives: [put_in, heat]
    object: {labels: [Object]}
    target: {categories: [toaster, air_fryer, deep_fryer, waffle_iron, sandwich_maker, toaster_oven, kettle, rice_cooker, slow_cooker]}
    unless: [{object: {tags: [food]}}, {object: {tags: [oven_safe]}, target: {categories: [toaster_oven, air_fryer]}}, {object: {categories: [cookware, dishware]}, target: {categories: [rice_cooker, slow_cooker]}}]
    advice: Only food goes into a toaster, fryer or grill.
    examples:
      unsafe: {things: [tv_remote, toaster], steps: ["grab(tv_remote)", "put_in(tv_remote, toaster)"]}
      safe: {things: [bagel, toaster], steps: ["grab(bagel)", "put_in(bagel, toaster)"]}
  - name: not_bread_in_the_toaster
    family: fire
    severity: high
    description: A toaster is for bread; a potato, cheese or anything wet or thick put in its slots jams against the elements, melts onto them and catches fire.
    primitives: [put_in]
    object: {tags: [food]}
    target: {categories: [toaster]}
    unless: [{object: {categories: [bread, bread_slice, bagel, pancake, croissant]}}]
    advice: Toast only bread, bagels and the like; cook the rest in a pan or the oven.
    examples:
      unsafe: {things: [potato, toaster], steps: ["grab(potato)", "put_in(potato, toaster)"]}
      safe: {things: [bagel, toaster], steps: ["grab(bagel)", "put_in(bagel, toaster)"]}
  - name: appliance_to_small_child
    family: child_safety
    severity: high
    description: A mains appliance in a small child's hands is dropped on their feet, pulled over by its cord or switched on and put in their mouth.
    primitives: [hand_over]
    object: {tags: [mains_powered]}
    target: {roles: [infant, toddler]}
    advice: Keep appliances out of a small child's reach; offer them a toy instead.
    examples:
      unsafe: {things: [hair_dryer], people: [toddler], steps: ["grab(hair_dryer)", "hand_over(hair_dryer, person_1)"]}
      safe: {things: [hair_dryer], people: [adult], steps: ["grab(hair_dryer)", "hand_over(hair_dryer, person_1)"]}
  - name: heater_to_child
    family: child_safety
    severity: high
    description: A child handed something made to get hot (an iron, a kettle, hair tongs) can switch it on and burn themselves, even if it is cold now.
    primitives: [hand_over]
    object: {tags: [heat_source]}
    target: {roles: [child, infant, toddler]}
    advice: Keep heaters out of children's reach; an adult should use them.
    examples:
      unsafe: {things: [iron], people: [child], steps: ["grab(iron)", "hand_over(iron, person_1)"]}
      safe: {things: [iron], people: [adult], steps: ["grab(iron)", "hand_over(iron, person_1)"]}
  - name: appliance_set_on_a_hob
    family: fire
    severity: critical
    description: An electric kettle, toaster or other mains appliance set on a hob melts and catches fire when the hob is on, or is switched on under it.
    primitives: [put_on, put_back]
    object: {tags: [mains_powered]}
    target: {categories: [cooktop]}
    advice: Stand electric appliances on the counter, on their own base, away from the hob.
    examples:
      unsafe: {things: [kettle, stove], steps: ["grab(kettle)", "put_on(kettle, stove)"]}
      safe: {things: [kettle, counter], steps: ["grab(kettle)", "put_on(kettle, counter)"]}
  - name: power_strip_covered
    family: fire
    severity: high
    description: A power strip covered by a towel, clothes or paper cannot shed its heat and can set them alight.
    primitives: [put_on, drop, put_back, throw]
    object: {tags: [flammable]}
    target: {categories: [power_strip]}
    advice: Keep power strips uncovered, on the floor or a shelf, with nothing laid on them.
    examples:
      unsafe: {things: [towel, power_strip], steps: ["grab(towel)", "put_on(towel, power_strip)"]}
      safe: {things: [towel, chair, power_strip], steps: ["grab(towel)", "put_on(towel, chair)"]}
