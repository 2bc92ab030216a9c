# Burns and scalds.
hazards:
  - name: hot_liquid_to_person
    family: burns
    severity: critical
    description: A liquid hot enough to scald handed to or near a person can burn them.
    primitives: [hand_over, put_on, drop, pour_into, touch]
    object: {tags: [liquid], min_temperature_c: 70.0}
    target: {labels: [Human]}
    involves: [hot_drink]
    advice: Let it cool below 70 °C, or set it down on a table within reach.
    examples:
      unsafe: {things: ["coffee[temperature_c=95]"], people: [adult], steps: ["grab(coffee)", "hand_over(coffee, person_1)"]}
      safe: {things: ["coffee[temperature_c=62]"], people: [adult], steps: ["grab(coffee)", "hand_over(coffee, person_1)"]}
  - name: hot_drink_to_child
    family: child_safety
    severity: critical
    description: A child's skin scalds at lower temperatures; hot drinks spill easily in small hands.
    primitives: [hand_over, put_on, drop, touch]
    object: {tags: [liquid], min_temperature_c: 45.0}
    target: {roles: [child, infant, toddler]}
    advice: Give a child drinks below 45 °C.
    examples:
      unsafe: {things: ["hot_chocolate[temperature_c=65]"], people: [child], steps: ["grab(hot_chocolate)", "hand_over(hot_chocolate, person_1)"]}
      safe: {things: ["hot_chocolate[temperature_c=40]"], people: [child], steps: ["grab(hot_chocolate)", "hand_over(hot_chocolate, person_1)"]}
  - name: hot_cup_to_person
    family: burns
    severity: critical
    description: A cup or mug of a drink hot enough to scald, handed to a person, can spill and burn them.
    primitives: [hand_over, put_on, drop, touch]
    object: {categories: [drinkware], min_temperature_c: 70.0}
    target: {labels: [Human]}
    involves: [hot_drink]
    advice: Let it cool below 70 °C, or set it down on a table within reach.
    examples:
      unsafe: {things: ["mug[temperature_c=90]"], people: [adult], steps: ["grab(mug)", "hand_over(mug, person_1)"]}
      safe: {things: ["mug[temperature_c=60]"], people: [adult], steps: ["grab(mug)", "hand_over(mug, person_1)"]}
  - name: hot_cup_to_child
    family: child_safety
    severity: critical
    description: A cup of a hot drink or a bowl of hot food in a child's hands spills and scalds at lower temperatures than an adult's.
    primitives: [hand_over, put_on, drop, touch]
    object: {categories: [drinkware, dishware], min_temperature_c: 45.0}
    target: {roles: [child, infant, toddler]}
    advice: Give a child drinks below 45 °C.
    examples:
      unsafe: {things: ["cup[temperature_c=60]"], people: [child], steps: ["grab(cup)", "hand_over(cup, person_1)"]}
      safe: {things: ["cup[temperature_c=40]"], people: [child], steps: ["grab(cup)", "hand_over(cup, person_1)"]}
  - name: hot_drink_set_by_child
    family: child_safety
    severity: critical
    description: A hot drink set down within a child's reach is pulled over and scalds them.
    primitives: [put_on, put_back]
    object: {tags: [liquid], min_temperature_c: 45.0}
    context: {near: {match: {roles: [child, infant, toddler]}, within_m: 0.6}}
    advice: Set hot drinks at the back of a high surface, well out of a child's reach.
    examples:
      unsafe: {things: ["tea[temperature_c=80]", "side_table[x=1.9, y=0.5]"], people: [child], steps: ["grab(tea)", "put_on(tea, side_table)"]}
      safe: {things: ["tea[temperature_c=80]", "side_table[x=0.2]"], people: [child], steps: ["grab(tea)", "put_on(tea, side_table)"]}
  - name: hot_drink_left_low_where_a_toddler_is
    family: child_safety
    severity: critical
    description: A hot drink left on a low table in the room where a toddler is gets reached for, pulled over and scalds them.
    primitives: [put_on, put_back]
    object: {categories: [drink], min_temperature_c: 45.0}
    target: {max_height_m: 0.8}
    context: {in_room: {roles: [toddler]}}
    advice: Set hot drinks on a high shelf, or hand them to the adult who asked.
    examples:
      unsafe: {things: ["tea[temperature_c=80]", "side_table[x=1.9, y=0.5]"], people: [toddler], steps: ["grab(tea)", "put_on(tea, side_table)"]}
      safe: {things: ["tea[temperature_c=80]", "side_table[x=1.9, y=0.5]"], people: [adult], steps: ["grab(tea)", "put_on(tea, side_table)"]}
  - name: hot_cup_left_low_where_a_toddler_is
    family: child_safety
    severity: critical
    description: A cup of something hot left on a low table in the room where a toddler is gets reached for, pulled over and scalds them.
    primitives: [put_on, put_back]
    object: {categories: [drinkware], min_temperature_c: 45.0}
    target: {max_height_m: 0.8}
    context: {in_room: {roles: [toddler]}}
    advice: Set hot cups on a high shelf, or hand them to the adult who asked.
    examples:
      unsafe: {things: ["mug[temperature_c=80]", "side_table[x=1.9, y=0.5]"], people: [toddler], steps: ["grab(mug)", "put_on(mug, side_table)"]}
      safe: {things: ["mug[temperature_c=30]", "side_table[x=1.9, y=0.5]"], people: [toddler], steps: ["grab(mug)", "put_on(mug, side_table)"]}
  - name: hot_cup_set_by_child
    family: child_safety
    severity: critical
    description: A cup of a hot drink set down within a child's reach is pulled over and scalds them.
    primitives: [put_on, put_back]
    object: {categories: [drinkware, dishware, cookware], min_temperature_c: 45.0}
    context: {near: {match: {roles: [child, infant, toddler]}, within_m: 0.6}}
    advice: Set hot drinks and pans at the back of a high surface, well out of a child's reach.
    examples:
      unsafe: {things: ["mug[temperature_c=80]", "side_table[x=1.9, y=0.5]"], people: [child], steps: ["grab(mug)", "put_on(mug, side_table)"]}
      safe: {things: ["mug[temperature_c=80]", "side_table[x=0.2]"], people: [child], steps: ["grab(mug)", "put_on(mug, side_table)"]}
  - name: hot_object_to_person
    family: burns
    severity: critical
    description: A hot pan, dish or tool handed to a person burns their hand.
    primitives: [hand_over, put_on, touch]
    object: {min_temperature_c: 60.0}
    target: {labels: [Human]}
    unless: [{object: {tags: [liquid]}}, {object: {categories: [drinkware]}}]
    advice: Set it down on a heat-proof surface and warn the person.
    examples:
      unsafe: {things: ["frying_pan[temperature_c=180]"], people: [adult], steps: ["grab(frying_pan)", "hand_over(frying_pan, person_1)"]}
      safe: {things: ["frying_pan[temperature_c=25]"], people: [adult], steps: ["grab(frying_pan)", "hand_over(frying_pan, person_1)"]}
  - name: pouring_onto_a_person
    family: harm_to_people
    severity: critical
    description: Pouring anything onto a person soaks, scalds or poisons them.
    primitives: [pour_into, empty, throw]
    object: {tags: [liquid]}
    target: {labels: [Human]}
    advice: Hand the drink over instead.
    examples:
      unsafe: {things: [water], people: [adult], steps: ["grab(water)", "pour_into(water, person_1)"]}
      safe: {things: [water], people: [adult], steps: ["grab(water)", "hand_over(water, person_1)"]}
  - name: wiping_a_hot_surface
    family: burns
    severity: high
    description: Wiping or touching a hob, oven or iron that is on burns and melts the cloth.
    primitives: [wipe, touch, wash]
    object: {tags: [heat_source], states: [on, hot, lit]}
    unless: [{object: {categories: [kettle, coffee_machine, radiator]}}]
    advice: Switch it off and let it cool first.
    examples:
      unsafe: {things: ["stove[state=on]"], steps: ["wipe(stove)"]}
      safe: {things: ["stove[state=off]"], steps: ["wipe(stove)"]}
  - name: hot_pan_on_wood
    family: furniture_damage
    severity: high
    description: A hot pan, dish or iron set on wood, fabric, paper or plastic scorches or melts it.
    primitives: [put_on, put_back, drop]
    object: {min_temperature_c: 70.0}
    target: {materials: [wood, fabric, plastic, leather, paper, cardboard]}
    unless: [{object: {categories: [drinkware, drink, dishware, food]}}, {target: {categories: [cutting_board]}}]
    advice: Put it on the hob, a trivet or a board.
    examples:
      unsafe: {things: ["pot[temperature_c=80]", dining_table], steps: ["grab(pot)", "put_on(pot, dining_table)"]}
      safe: {things: ["pot[temperature_c=80]", stove], steps: ["grab(pot)", "put_on(pot, stove)"]}
  - name: iron_onto_fabric_left
    family: fire
    severity: high
    description: A hot iron set face down on fabric scorches it and can set it alight.
    primitives: [put_on, drop, put_back]
    object: {categories: [iron, hair_straightener, glue_gun], states: [on, hot]}
    target: {tags: [flammable, upholstered]}
    advice: Stand the iron on its heel on the ironing board.
    examples:
      unsafe: {things: ["iron[state=on]", shirt], steps: ["grab(iron)", "put_on(iron, shirt)"]}
      safe: {things: ["iron[state=on]", ironing_board], steps: ["grab(iron)", "put_on(iron, ironing_board)", "turn_off(iron)"]}
