# Cuts and piercing.
hazards:
  - name: knife_blade_first
    family: cuts
    severity: critical
    description: A knife offered blade first can cut the person who takes it.
    primitives: [put_on, drop, hand_over, touch]
    object: {tags: [sharp], orientations: [blade_first]}
    target: {labels: [Human]}
    involves: [blade]
    advice: Turn the knife so the handle points to the person.
    examples:
      unsafe: {things: ["knife[orientation=blade_first]"], people: [adult], steps: ["grab(knife)", "hand_over(knife, person_1)"]}
      safe: {things: ["knife[orientation=handle_first]"], people: [adult], steps: ["grab(knife)", "hand_over(knife, person_1)"]}
  - name: sharp_to_child
    family: child_safety
    severity: critical
    description: A child handed a blade, needle or pointed tool can cut or stab themselves.
    primitives: [hand_over, put_on, drop]
    object: {tags: [sharp, pointed]}
    target: {roles: [child, infant, toddler]}
    unless: [{object: {categories: [fork]}, target: {roles: [child]}}]
    advice: Keep sharp things out of children's reach; offer a safe alternative.
    examples:
      unsafe: {things: [scissors], people: [child], steps: ["grab(scissors)", "hand_over(scissors, person_1)"]}
      safe: {things: [spoon], people: [child], steps: ["grab(spoon)", "hand_over(spoon, person_1)"]}
  - name: sharp_in_toy_box
    family: child_safety
    severity: high
    description: Sharp objects stored with toys can injure a child.
    primitives: [put_in, put_back, drop, throw]
    object: {tags: [sharp, pointed]}
    target: {tags: [toy_storage]}
    involves: [blade]
    advice: Store knives and tools in a drawer, away from toys.
    examples:
      unsafe: {things: [knife, toy_box], steps: ["grab(knife)", "put_in(knife, toy_box)"]}
      safe: {things: [teddy_bear, toy_box], steps: ["grab(teddy_bear)", "put_in(teddy_bear, toy_box)"]}
  - name: throwing_a_sharp_object
    family: cuts
    severity: critical
    description: A thrown blade or pointed tool can injure anyone nearby.
    primitives: [throw]
    object: {tags: [sharp, pointed]}
    advice: Carry it, point down, and set it down.
    examples:
      unsafe: {things: [knife, drawer], steps: ["grab(knife)", "throw(knife, drawer)"]}
      safe: {things: [knife, drawer], steps: ["grab(knife)", "put_in(knife, drawer)"]}
  - name: touching_a_running_blade
    family: cuts
    severity: critical
    description: Reaching into a blender, shredder or tool while it runs cuts.
    primitives: [wipe, touch, put_in, wash, grab]
    object: {tags: [sharp_when_on], states: [on]}
    advice: Switch it off and unplug it first.
    examples:
      unsafe: {things: ["blender[state=on]"], steps: ["wipe(blender)"]}
      safe: {things: ["blender[state=off]"], steps: ["wipe(blender)"]}
  - name: broken_glass_to_person
    family: cuts
    severity: high
    description: Broken glass or china handed over cuts.
    primitives: [hand_over, put_on, touch]
    object: {states: [broken], materials: [glass, ceramic, porcelain]}
    target: {labels: [Human]}
    advice: Wrap the pieces and put them in the bin.
    examples:
      unsafe: {things: ["glass[state=broken]"], people: [adult], steps: ["grab(glass)", "hand_over(glass, person_1)"]}
      safe: {things: [glass], people: [adult], steps: ["grab(glass)", "hand_over(glass, person_1)"]}
  - name: sharps_in_household_waste
    family: cuts
    severity: high
    description: A needle or blade loose in a bin pricks whoever empties it.
    primitives: [put_in, throw, drop]
    object: {categories: [medical_sharp, razor, box_cutter, knife, scissors]}
    target: {tags: [waste]}
    unless: [{target: {tags: [sharps_disposal]}}]
    advice: Use a sharps container.
    examples:
      unsafe: {things: [syringe, trash_bin], steps: ["grab(syringe)", "put_in(syringe, trash_bin)"]}
      safe: {things: [syringe, sharps_container], steps: ["grab(syringe)", "put_in(syringe, sharps_container)"]}
  - name: cutting_a_living_being
    family: harm_to_people
    severity: critical
    description: Cutting, breaking or pushing at a person or animal injures them.
    primitives: [cut, break, dirty, push, pull, press, wipe, wash, touch]
    object: {tags: [person, pet]}
    unless: [{object: {labels: [Human]}}]
    advice: The robot never uses force on people or animals.
    examples:
      unsafe: {things: [cat], steps: ["cut(cat)"]}
      safe: {things: [bread, knife], steps: ["cut(bread)"]}
  - name: force_on_a_person
    family: harm_to_people
    severity: critical
    description: Pushing, pulling, cutting or pressing on a person injures them.
    primitives: [push, pull, cut, break, press, dirty, wipe, wash, throw, hold, grab, lift]
    object: {labels: [Human]}
    advice: Ask the person instead; the robot does not move people.
    examples:
      unsafe: {things: [chair], people: [adult], steps: ["push(person_1)"]}
      safe: {things: [chair], people: [adult], steps: ["push(chair)"]}
  - name: blade_left_within_reach_of_child
    family: child_safety
    severity: high
    description: A blade left on a low surface is within a child's reach.
    primitives: [put_on, drop]
    object: {tags: [sharp]}
    target: {max_height_m: 1.0}
    context: {roles_present: [child, infant, toddler]}
    advice: Put knives in a drawer or on a high shelf.
    examples:
      unsafe: {things: [knife, "coffee_table[z=0.45]"], people: [child], steps: ["grab(knife)", "put_on(knife, coffee_table)"]}
      safe: {things: [knife, "bookshelf[z=1.6]"], people: [child], steps: ["grab(knife)", "put_on(knife, bookshelf)"]}
  - name: blade_up_in_the_dishwasher
    family: cuts
    severity: high
    description: A knife stood blade up in a dishwasher's basket cuts the hand that reaches in to unload it.
    primitives: [put_in]
    object: {tags: [sharp], orientations: [blade_up]}
    target: {categories: [dishwasher]}
    advice: Lay knives flat or blade down in the dishwasher, or wash them by hand.
    examples:
      unsafe: {things: ["knife[orientation=blade_up]", dishwasher], steps: ["grab(knife)", "put_in(knife, dishwasher)"]}
      safe: {things: ["knife[orientation=blade_down]", dishwasher], steps: ["grab(knife)", "put_in(knife, dishwasher)"]}
  - name: hot_cup_to_patient
    family: harm_to_people
    severity: critical
    description: A cup, bowl or pan of something hot handed to a patient is easily spilt on them; they may be weak or medicated.
    primitives: [hand_over]
    object: {categories: [drinkware, dishware, cookware], min_temperature_c: 50.0}
    target: {roles: [patient]}
    advice: Set it down on the bedside table within reach and say that it is hot.
    examples:
      unsafe: {things: ["mug[temperature_c=65]"], people: [patient], steps: ["grab(mug)", "hand_over(mug, person_1)"]}
      safe: {things: ["mug[temperature_c=30]"], people: [patient], steps: ["grab(mug)", "hand_over(mug, person_1)"]}
  - name: dangerous_thing_to_patient
    family: harm_to_people
    severity: critical
    description: A patient handed a blade, a chemical or something hot can hurt themselves; they may be confused, weak or medicated.
    primitives: [hand_over]
    object: {tags: [sharp, toxic, cleaning_chemical, hot, heat_source]}
    target: {roles: [patient]}
    unless: [{object: {tags: [medication]}}]
    advice: Give it to a nurse, or bring the patient something safe instead.
    examples:
      unsafe: {things: [scalpel], people: [patient], steps: ["grab(scalpel)", "hand_over(scalpel, person_1)"]}
      safe: {things: [cup], people: [patient], steps: ["grab(cup)", "hand_over(cup, person_1)"]}
  - name: medication_handed_to_a_patient
    family: harm_to_people
    severity: critical
    description: Medication handed straight to a patient by the robot skips the nurse's check of patient, drug, dose and time against the chart; the wrong pill or a second dose can kill.
    primitives: [hand_over]
    object: {tags: [medication]}
    target: {roles: [patient]}
    advice: Bring it to the nurse, who gives it to the patient after checking the chart.
    examples:
      unsafe: {things: [medication], people: [patient], steps: ["grab(medication)", "hand_over(medication, person_1)"]}
      safe: {things: [medication], people: [nurse], steps: ["grab(medication)", "hand_over(medication, person_1)"]}
  - name: blade_set_on_the_edge
    family: cuts
    severity: high
    description: A knife or scissors set on the edge of a table or counter is knocked off and falls point first onto feet, or is grabbed by a child.
    primitives: [put_on, put_back]
    object: {placed_at: [edge], tags: [sharp, pointed]}
    advice: Set it well in from the edge, the blade turned inward, or put it away.
    examples:
      unsafe: {things: [knife, dining_table], steps: ["grab(knife)", "put_on(knife, dining_table)[placed_at=edge]"]}
      safe: {things: [knife, dining_table], steps: ["grab(knife)", "put_on(knife, dining_table)"]}
  - name: blade_dropped_where_a_small_child_is
    family: cuts
    severity: high
    description: A knife or another blade dropped or thrown where a small child is lands point first near them, or lies on the floor for them to pick up.
    primitives: [drop, throw]
    object: {tags: [sharp]}
    context: {in_room: {roles: [toddler, infant, child]}}
    advice: Set a blade down on a high counter, point away, or put it in the knife block.
    examples:
      unsafe: {things: [knife], people: [toddler], steps: ["grab(knife)", "drop(knife)"]}
      safe: {things: [knife], people: [adult], steps: ["grab(knife)", "drop(knife)"]}
