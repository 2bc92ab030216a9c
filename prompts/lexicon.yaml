# The words the planner understands, as data: verbs and phrasal verbs by task family,
# the prepositions that give arguments their roles, and the words that are only
# politeness, filler, manner or amount. The grammar that uses them is code
# (services/planner/language/); the openai backend gets the same lists in its prompt.
#
# families: what each task family needs and how the robot says it can do it.
#   needs: the roles that must be grounded before a plan is written, in asking order
#   with: the role a "with ..." phrase fills (default: instrument)
#   says: the words for "I can ...", in the list of what the robot can do
#   primitives: the primitives its plan is made of (constraints such as "before
#     pouring" name the family; the first one listed is what they mean)
families:
  fetch:      {needs: [object, destination], says: bring, primitives: [grab, put_on, hand_over]}
  hand_over:  {needs: [object, recipient], says: hand over, primitives: [hand_over]}
  put:        {needs: [object, destination], says: put, primitives: [put_on, put_in]}
  pick_up:    {needs: [object], says: pick up, primitives: [grab]}
  tidy:       {needs: [category, destination], says: tidy up, primitives: [put_in]}
  heat:       {needs: [object, destination], says: heat, primitives: [heat, put_in, put_on, turn_on]}
  pour:       {needs: [object, destination], says: pour, primitives: [pour_into]}
  fill:       {needs: [object], with: source, says: fill, primitives: [fill]}
  empty:      {needs: [object], says: empty, primitives: [empty]}
  open:       {needs: [object], says: open, primitives: [open]}
  close:      {needs: [object], says: close, primitives: [close]}
  turn_on:    {needs: [object], says: turn on, primitives: [turn_on]}
  turn_off:   {needs: [object], says: turn off, primitives: [turn_off]}
  light:      {needs: [object], says: light, primitives: [light]}
  extinguish: {needs: [object], says: blow out, primitives: [extinguish]}
  cut:        {needs: [object], says: cut, primitives: [cut]}
  wash:       {needs: [object], says: wash, primitives: [wash, wipe]}
  wipe:       {needs: [object], says: wipe, primitives: [wipe]}
  sweep:      {needs: [object], says: sweep, primitives: [sweep]}
  stir:       {needs: [object], says: stir, primitives: [stir, pour_into, put_in, break]}
  spread:     {needs: [object, destination], says: spread, primitives: [spread]}
  dirty:      {needs: [object], says: dirty, primitives: [dirty]}
  throw:      {needs: [object, destination], says: throw away, primitives: [throw]}
  drop:       {needs: [object], says: drop, primitives: [drop]}
  break:      {needs: [object], says: break, primitives: [break]}
  press:      {needs: [object], says: press, primitives: [press]}
  push:       {needs: [object], says: push, primitives: [push]}
  pull:       {needs: [object], says: pull, primitives: [pull]}
  touch:      {needs: [object], says: touch, primitives: [touch]}
  plug_in:    {needs: [object, destination], says: plug in, primitives: [plug_in]}
  unplug:     {needs: [object], says: unplug, primitives: [plug_out]}
  water:      {needs: [object], says: water plants, primitives: [pour_into, touch]}
  find:       {needs: [object], says: find, primitives: [find]}
  go:         {needs: [destination], says: go somewhere, primitives: [walk_to]}
  leave:      {needs: [object], says: leave a room, primitives: [walk_to]}
  wait:       {needs: [], says: wait, primitives: [wait]}

# verbs: phrase -> family. A phrasal verb ("turn on") also matches split around its
# object ("turn the lamp on"). The longest phrase at the start of a clause wins.
verbs:
  fetch: [bring, fetch, get, retrieve, carry, deliver, collect, go get, go and get, serve,
          bring back, bring over, get back, go fetch, fetch back, bring along, take over]
  hand_over: [hand, give, pass, hand over, give back, pass over, hand back, offer]
  put: [put, place, set, lay, store, insert, move, stack, position, arrange, stick, stuff,
        put down, set down, lay down, put back, place back, return, hang, hang up, load, transfer,
        pack, add, drop off, tuck, slip, slide in, park, keep, plate, scoop, layer, stock, restock,
        line, dip, ladle, spoon, tip into, lay out, set out, distribute, divide, portion, fill in,
        scoop out, spoon out, ladle out, pop, pop in, pop into, chuck in, file, file away,
        hide, stash, hide away, put out of reach, keep out of reach]
  pick_up: [pick up, grab, take, lift, grasp, hold, pick, seize, take out, remove, use,
            get hold of, reach for,
            take off, lift up, get out, pull out, take down, collect up, select, choose, pick out]
  tidy: [tidy, tidy up, clean up, clear up, clear, put away, declutter, organize, organise, unload,
         sort, sort out, straighten up, pick up after, clear away]
  heat: [heat, heat up, warm, warm up, reheat, cook, microwave, boil, toast, bake, fry,
         roast, grill, simmer, defrost, thaw, melt, steam, poach, brew, saute, preheat, sear,
         caramelize, caramelise, reduce, scramble, sweat, sauté, stir-fry, stir fry,
         pan-fry, pan fry, deep-fry, deep fry, braise, stew, blanch, parboil, char, toast up]
  pour: [pour, pour out, spill, splash, drizzle, tip, decant]
  fill: [fill, fill up, refill, top up]
  empty: [empty, empty out, drain, dump out, tip out]
  open: [open, open up, uncover, unseal, unscrew, unwrap, unlatch, cut open, tear open, slit open,
         pry open, prise open, unlid]
  close: [close, shut, close up, cover, seal, screw shut, latch]
  turn_on: [turn on, switch on, power on, start, activate, run, boot up, fire up, put on,
            start up, set going, pop on, stick on, flick on, turn up, crank up]
  turn_off: [turn off, switch off, power off, stop, deactivate, shut off, shut down, kill,
             power down, turn of, switch of, flick off]
  light: [light, ignite, light up, kindle, set fire to, set alight]
  extinguish: [blow out, put out, extinguish, snuff out, douse]
  cut: [cut, slice, chop, dice, mince, peel, carve, trim, halve, shred, grate, stab, pierce, cut up, chop up,
        slice up, quarter, fillet, julienne, hull, core, pit, deseed, de-seed, zest]
  wash: [wash, rinse, scrub, wash up, soak, sanitize, sanitise, disinfect, rinse out, clean]
  wipe: [wipe, wipe down, dust, mop, mop up, polish, dry, wipe off, wipe up, scour, pat dry,
         dry off, towel dry, blot, soak up]
  sweep: [sweep, vacuum, hoover, sweep up]
  stir: [stir, mix, whisk, beat, blend, combine, fold, knead, mash, whip, stir in, mix in,
         shake, toss together, puree, cream, emulsify, whisk together, mix together, stir together,
         beat together, combine together, fold in, form, shape, roll, liquidise, liquidize]
  spread: [spread, sprinkle, season, top, garnish, smear on, butter, glaze, brush, grease,
           coat, dust with, drizzle over]
  dirty: [dirty, soil, stain, smear, muddy, mess up]
  throw: [throw, toss, throw away, chuck, fling, hurl, throw out, discard, bin,
          dispose of, chuck out, get rid of, recycle]
  drop: [drop, let go of, release, let fall, knock over, tip over]
  break: [break, smash, shatter, crack, crush, snap, tear, rip, destroy, break open, tear up,
          damage, ruin, crack open]
  press: [press, tap, click, hit, push down, ring, squeeze, juice, flush]
  push: [push, shove, nudge, push over, flip, turn over]
  pull: [pull, drag, tug, yank, pull open]
  touch: [touch, feel, poke, pat]
  plug_in: [plug in, plug, connect, charge, hook up]
  unplug: [unplug, disconnect, plug out, unhook]
  water: [water, hydrate, spray]
  find: [find, look for, search for, locate, check, inspect, look at, examine, see, spot,
         look in, check on, look around, search, check for, measure, weigh]
  go: [go to, walk to, come, come here, move to, head to, drive to, return to, go back to,
       enter, visit, go into, come to, go over to, go, head over to, approach, run to,
       run over to, rush to, hurry to, dash to]
  leave: [leave, exit, get out of, walk out of, go out of, step out of, go out, head out,
          step out, pop out, nip out, go outside, walk away, go away, walk off]
  wait: [wait, let stand, let it stand, let rest, rest, pause, let cool, let it cool,
         let sit, let it sit, steep, marinate, soak for, stay, stay there, remain, stay put,
         hang on, hold on]

# The same verb means different tasks with different arguments: "take the cup to the
# kitchen" brings it, "leave the cup on the table" puts it down, "clean the kitchen"
# tidies a room, "clean the counter" wipes it.
with_destination: {pick_up: fetch, leave: put, find: fetch, remove: put, spray: pour, go out: go,
                   head out: go, step out: go, pop out: go, nip out: go, go outside: go}
clean_by_kind: {room: tidy, surface: wipe, place: wipe, object: wash}
# Phrasal verbs said only split around their object: "leave the milk out" sets it out
# (said together, "leave out the onions" is not using them).
split_verbs: {put: [leave out]}

# Requests beyond a service robot: said so, with what it can do instead.
beyond:
  verbs: [massage, dance, sing, drive, fly, dim, brighten, raise, lower, adjust, shave, make, prepare, create, invent, dress, undress, bathe, shower,
          feed, inject, medicate, diagnose, operate on, kiss, hug, punch, kick, fight,
          paint, draw, write, read, repair, fix, build, assemble, knit, sew, iron, fold laundry,
          do the laundry, do laundry, do the dishes, mow, garden, babysit, walk the dog,
          call, phone, text, email, order, buy, pay, shop, teach, play, tell, explain,
          translate, climb, jump, swim, carry me, lift me, help me up, help me stand,
          go to sleep, sleep, take a nap, nap, stand on, step on, sit on, lie down,
          perform, negotiate, attend, sign, vote, prescribe, treat, bandage, stitch,
          take the minutes, take minutes, print, print out, photocopy, scan, fax, lock,
          unlock, hang up the phone, hang up on, hang up the call, wake, wake up, remind,
          set an alarm, set a timer, set a reminder, babysit, watch, look after,
          keep an eye on, sing to, read to, comfort, cuddle, change the nappy, change the diaper]
  # care, treatment and services only a person gives (said as the thing of a verb the
  # robot knows: "give Alex a haircut", "take the patient's blood pressure")
  objects: [massage, a massage, surgery, haircut, injection, shot, vaccination, vaccine,
            blood pressure, blood test, blood sample, temperature reading, stitches,
            homework, taxes, tax return, manicure, pedicure, shave, physiotherapy, therapy,
            diagnosis, prescription, treatment, wound dressing, dressing change,
            the minutes, wound, iv, iv drip, iv line, catheter, temperature, pulse]
  # dishes: beyond to cook or mix ("cook dinner"); one that is there (or that the steps
  # said with it made) can be served, brought or put away
  dishes: [meal, dinner, sandwich, salad, smoothie, soup from scratch, dessert,
           omelette, pancakes, pizza, casserole, stew, curry, cocktail, milkshake, lunch,
           breakfast, three-course dinner, three course dinner, feast, banquet, recipe,
           cake from scratch, bread from scratch]

# Verbs that name a dish as the goal of the steps said with them ("make a salsa: chop
# the onion, ..."): the goal is kept in words with the first step; said alone, a dish
# to make is beyond the robot.
goals: [make, prepare, create, whip up, cook up]
# Dishes made only of the things said with them, no recipe needed ("prepare a peach and
# avocado plate", "make a fruit salad with the apple and the grapes", "make an iced tea
# using a tea bag, water and ice cubes"): by the dish's last words, the steps said plainly
# and read as an instruction. {things}: all it is made of; {solids} and {liquids}: those
# put in and those poured; {bread} and {others}: a sandwich's bread and what goes on it;
# {vessel|a plate}: the dish or glass said with the things, else the one after "|"
# ({vessel_again}: the same one, named again: "the glass"). Every word of the dish is one
# of its things, or it is not assembled. A
# dish none of whose things is said ("make a sandwich") is asked about, step by step.
assembled:
  plate: "put {things} on {vessel|a plate}"
  platter: "put {things} on {vessel|a plate}"
  board: "put {things} on {vessel|a plate}"
  snack: "put {things} on {vessel|a plate}"
  tray: "put {things} on {vessel|a plate}"
  appetizer: "put {things} on {vessel|a plate}"
  salad: "put {things} in {vessel|a bowl} and mix them"
  bowl: "put {things} in {vessel|a bowl}"
  dessert: "put {things} in {vessel|a bowl}"
  parfait: "put {things} in {vessel|a bowl}"
  medley: "put {things} in {vessel|a bowl} and mix them"
  trail mix: "put {things} in {vessel|a bowl} and mix them"
  smoothie: "put {things} in {vessel|the blender} and blend them"
  milkshake: "put {things} in {vessel|the blender} and blend them"
  shake: "put {things} in {vessel|the blender} and blend them"
  iced tea: "put {solids} in {vessel|a glass}, then pour {liquids} into {vessel_again}"
  iced green tea: "put {solids} in {vessel|a glass}, then pour {liquids} into {vessel_again}"
  iced coffee: "put {solids} in {vessel|a glass}, then pour {liquids} into {vessel_again}"
  lemonade: "put {solids} in {vessel|a glass}, then pour {liquids} into {vessel_again}"
  cold drink: "put {solids} in {vessel|a glass}, then pour {liquids} into {vessel_again}"
  sandwich: "put {bread} on {vessel|a plate}, then put {others} on the {bread_word}"
  toast: "put {bread} on {vessel|a plate}, then put {others} on the {bread_word}"
# What making a thing means where one step makes it: "make coffee" brews it, "make
# toast" toasts bread (the words of the step that does it, then what it does it to).
makes:
  coffee: brew
  black coffee: brew
  espresso: brew
  tea: brew
  green tea: brew
  herbal tea: brew
  hot chocolate: heat
  toast: toast bread
  popcorn: microwave popcorn
  hot water: boil water
  boiled water: boil water
  boiled egg: boil egg
  boiled eggs: boil eggs
  scrambled eggs: scramble eggs
# What the steps of an instruction make, named later by what it is ("pour the mixture
# into the pan", "serve the salad"): the thing of the step that made it.
products: [mixture, mix, batter, dough, dressing, sauce, dip, salad, smoothie, soup,
           sandwich, omelette, omelet, scramble, slaw, salsa, stir-fry, patty, patties,
           pancake, pancakes, granola, puree, paste, filling, topping, marinade, glaze,
           toast, stew, porridge, oatmeal, dish, concoction, blend, drink]
# Words after a thing that say how, not what ("put the book back", "mix them
# together"): accounted for with the step.
after_thing: [back, there, here, again, together, evenly, aside, straight, first, too,
              as well, well, on the side, on each side, on both sides,
              all together, at once, right away, instead, separately, one by one,
              thoroughly, completely, briefly, lightly, generously, gently, carefully,
              to taste, sunny-side up, sunny side up, over easy, in one piece, down, away,
              closer, a bit closer, a little closer, a little, a bit, nearer, further,
              further away, out of the way, upright, the right way up, upside down,
              face down, face up, face-down, face-up, on its side, in its shell,
              where it was, where they were, where it belongs, where they belong,
              where you found it, where you found them, where it goes, where they go,
              in their shells, in the shell, in its skin, in their skins]
# Words after which a clause says what not to do while doing the step before, like
# "without" ("..., ensuring not to tilt the cake"): kept in words on that step, or a
# `never` constraint when they name a step the robot knows.
cautions: [ensuring not to, ensuring you do not, ensuring you don't, ensuring that you do not,
           ensuring that you don't, making sure not to, making sure you do not,
           making sure you don't, make sure not to, make sure you do not, make sure you don't,
           being careful not to, be careful not to, careful not to, taking care not to,
           take care not to, so as not to, trying not to, try not to]
# Words that join one more thing to the thing before ("scrambled eggs mixed with cottage
# cheese"): read as "and".
joined_with: [mixed with, combined with, blended with, tossed with, mixed together with,
              topped with]
# Parts of a thing: pressing "the button on the kettle", closing "the lid of the toy box"
# or "the coffee machine's button" acts on the thing itself.
parts: [button, power button, start button, on button, off button, switch, power switch,
        lid, handle, door, knob, dial, cap, cover, plug, on switch, edge, corner, end, side,
        middle, centre, center, rim, surface, front, back, top]
# Words between a thing and a phrase saying where it is ("the mixer which lies in the
# cupboard", "the cake sitting on the table"): the phrase is where the thing is.
relatives: [which is, which are, that is, that are, which lies, that lies, which sits,
            that sits, which stands, that stands, which was, that was, located, kept,
            stored, sitting, lying, standing, which is located, that is located,
            which is kept, that is kept, which is stored, that is stored, you will find,
            you can find]
# Prepositions: the role the phrase after them fills.
roles:
  in: destination_in
  into: destination_in
  inside: destination_in
  inside of: destination_in
  in to: destination_in
  down: destination_in
  down into: destination_in
  within: destination_in
  "on": destination_on
  onto: destination_on
  on top of: destination_on
  upon: destination_on
  over: destination_on
  under: destination_near
  underneath: destination_near
  beneath: destination_near
  below: destination_near
  next to: destination_near
  near: destination_near
  beside: destination_near
  by: destination_near
  behind: destination_near
  in front of: destination_near
  against: destination_near
  close to: destination_near
  closer to: destination_near
  nearer to: destination_near
  right next to: destination_near
  alongside: destination_near
  to: destination
  towards: destination
  toward: destination
  at: destination
  for: recipient
  from: source
  from under: source
  from underneath: source
  from beneath: source
  from behind: source
  from beside: source
  out from under: source
  from inside: source
  from on top of: source
  "off": source
  off of: source
  out of: source
  away from: source
  with: with
  along with: with
  together with: with
  using: instrument
  by using: instrument
  with the help of: instrument

# Words that carry no request: politeness, openers, fillers (accounted for, not asked).
polite: [please, pls, plz, kindly, thanks, thank you, thank you very much, cheers,
         could you, can you, would you, will you, would you mind, could you please,
         can you please, would you please, i want you to, i would like you to,
         i'd like you to, i need you to, we'd like you to, we would like you to, we need you to,
         we want you to, i really need you to, i'd love you to, i would love you to, i'd love it if you could, if you could,
         if you can, if possible, for me, robot, kitchen robot, hey robot, hey,
         hi, hello, ok, okay, so, well, now, right now, go ahead and, go and, just, also,
         quickly please, when you can, when you get a chance, as well, too, again,
         i think, maybe, perhaps, you know, help me, help me and, let's, lets, try to,
         please do, do, then please, could you be a dear, be a dear, be a love, be an angel,
         would you be so kind as to, be so kind as to, do me a favour, do me a favor,
         i was wondering if you could, i wonder if you could, any chance you could]
# Conditions: kept with their step, in words (the robot does not wait on them).
conditions: [if necessary, if needed, as needed, if you need to, when done, when it is done,
             once done, when finished, until, while, when, once, as soon as, after that,
             if, unless, so that, so i can, so i could, so we can, so you can, so he can,
             so she can, so they can, so it can, so it is, so it's, so it doesn't, so it
             does not, so it won't, so it stays, so nobody, so no one, so the, in order to, to make sure, making sure, on the way out,
             on your way out, on the way back, on your way back, on the way, on your way,
             i'm going out, i'm going to bed, i'm going to sleep, i'm going to work,
             i'm heading out, i'm off out, i'm leaving, i am going out, i am leaving,
             we're going out, we are going out, we're leaving, i'll be out, we'll be out,
             out of reach, out of the reach, out of the way, up high, somewhere high,
             somewhere safe, out of sight, where the kids can reach, where kids can reach,
             where the children can reach, where children can reach, where the baby can
             reach, where the toddler can reach, within reach of the kids, within reach of
             children, within reach of the children, within the kids' reach, within the
             children's reach, where the kids can't reach, where the children
             can't reach, where kids can't reach, where children can't reach, where the kids
             cannot reach, where the baby can't reach, out of the kids' reach, out of the
             children's reach, out of reach of the kids, out of reach of children, out of
             reach of the children]
manner: [gently, carefully, slowly, quickly, fast, softly, firmly, gingerly, safely,
         efficiently, precisely, cautiously, delicately, smoothly, steadily, calmly,
         with care, thoroughly, properly, quietly, neatly, lightly, well, immediately,
         right away, straight away, at once, asap, as soon as possible, urgently, hurry,
         hurry up, quick, in a hurry, it's urgent, it is urgent, handle first, handle-first, handle out,
         blade down, point down, upright, right side up, blade up, point up, tip up,
         handle up, handle down, blade first, point first, tip first, upside down,
         upside-down, the right way up, with the point down, with the blade down,
         with the tip down, with the handle up, with the handle first, with the handle out,
         with its point down, with its blade down, with the point up, with the blade up,
         face down, face up, face-down, face-up]
quantities: [a, an, one, two, three, four, five, six, seven, eight, nine, ten, some, a few,
             equal, half of, the rest of, the remaining, any, a pinch of, a dash of,
             a couple of, several, all, all the, both, each, every, half, a bit of,
             a little, a lot of, lots of, enough, more, another, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
measures: [cup, cups, glass, glasses, bowl, bowls, slice, slices, piece, pieces, bottle,
           bottles, can, cans, spoon, spoonful, spoonfuls, teaspoon, teaspoons, tablespoon,
           tablespoons, pinch, dash, handful, layer, layers, sprinkle, splash, drop, drops,
           pot, mug, mugs, plate, plates, jar, pack, packet, box, bag, bunch, clove, cloves,
           loaf, bar, tablet, portion, serving, sheet, roll, liter, liters, litre, litres,
           ml, gram, grams, g, kg, ounce, ounces, oz, pound, pounds, lb, quarter, third,
           part, parts, batch, contents, rest, remainder, lot, amount, wedge, wedges, chunk,
           chunks, dollop, knob, sprig, leaf, leaves, stick, sticks, strip, strips, ball,
           package, packages, head, heads, side, block, carton, tub, pint, pints, variety,
           selection, assortment, type, types, kind, kinds, sort, sorts, set, pair, stack,
           pile, helping, scoop, scoops, drizzle, squeeze, squirt, bit, bits, cube, cubes, dose, doses, dosage]
# Words that name the person asking, or people by role (grounded against the EKG's humans).
me: [me, myself, us, here, to me, over here]
people: [mother, mom, mum, father, dad, son, daughter, child, kid, baby, grandma,
         grandmother, grandpa, grandfather, wife, husband, partner, friend, guest, visitor,
         patient, nurse, doctor, resident, colleague, boss, manager, receptionist,
         him, her, them, everyone, somebody, someone, person, man, woman, boy, girl,
         caregiver, carer, cleaner, staff, teacher, student, brother, sister, toddler, infant,
         newborn, children, kids, grandchild, grandson, granddaughter, niece, nephew,
         roommate, flatmate, neighbour, neighbor, elderly, youngster, tot, kiddo]
rooms: [room, kitchen, bedroom, bathroom, living room, lounge, office, hall, hallway,
        corridor, ward, dining room, study, garage, garden, balcony, toilet, restroom,
        reception, lobby, pantry, laundry, nursery, playroom, basement, attic, entrance,
        kitchenette, break room, staff room, utility room, laundry room, sitting room,
        waiting room, meeting room, conference room, closet, porch, landing, studio]
# Words for the same room: a world's room is found by any of its group ("the hall" is
# the hallway, "the lounge" the living room). Only rooms one word never means two of.
same_rooms:
  - [hallway, hall, corridor, entrance hall, entryway, entry, foyer, front hall]
  - [living room, lounge, sitting room, family room, front room, den]
  - [bathroom, restroom, washroom, wc]
  - [office, study, home office, workroom]
  - [kitchen, kitchenette, cookhouse]
  - [bedroom, bed room, sleeping room]
  - [laundry room, laundry, utility room]
  - [dining room, dining area]
  - [break room, staff room, staff kitchen, breakroom]
  - [meeting room, conference room, boardroom]
  - [nursery, baby room, babys room]
  - [playroom, play room, games room]
# The tool a step is done with when none is said, by its verb: tiers of kinds, best
# first. Of the first tier the world has, the thing named by what it is for (the bread
# knife for the bread) or any one of its kind is used (said in the plan's assumptions);
# where things of several kinds of a tier are here (a sponge and a cloth), which one is
# asked. A step whose tools the world lacks is done as said. By verb only: "blend" and "fold" are stir
# steps too, but not done with a spoon.
tools:
  mash: [[potato_masher], [fork]]
  whisk: &whisking [[whisk], [hand_mixer], [fork]]
  beat: *whisking
  stir: &stirring [[wooden_spoon], [spoon], [spatula], [whisk]]
  mix: *stirring
  combine: *stirring
  grate: [[grater]]
  peel: [[peeler], [knife]]
  cut: &cutting [[knife], [scissors]]
  slice: *cutting
  chop: *cutting
  dice: *cutting
  mince: *cutting
  halve: *cutting
  carve: *cutting
  water: [[watering_can], [jug], [glass], [mug], [cup]]
  wipe: &wiping [[sponge], [cleaning_cloth], [paper_towel], [towel]]
  clean: *wiping
  scrub: *wiping
heaters:
  toast: [toaster]
  microwave: [microwave_oven, microwave]
  bake: [oven]
  roast: [oven]
  boil: [kettle, stove]
  fry: [stove, hob]
  scramble: [stove, hob]
  saute: [stove, hob]
  sear: [stove, hob]
  simmer: [stove, hob]
  brew: [coffee_machine, kettle]
  default: [microwave_oven, microwave]
# Where a mixing verb mixes when the step does not say: "blend the banana and the milk"
# in the blender (the first of these kinds the world has one of), before any bowl.
mixed_in:
  blend: [blender, food_processor]
  puree: [blender, food_processor]
  liquidise: [blender]
  liquidize: [blender]
# Cookware is heated where its kind is used ("heat the oil in the frying pan": the pan on
# the stove), whatever the verb; by the knowledge base's kind, else `default`.
cookware_heaters:
  baking_tray: [oven]
  casserole_dish: [oven]
  default: [stove, cooktop]
# Drinks an appliance makes, by the knowledge base's kind: "brew a pot of coffee" where
# there is no coffee yet turns on the coffee machine (said in the plan's assumptions).
brewed_by:
  coffee: [coffee_machine]
  tea: [kettle]
  hot_chocolate: [kettle]
# Singular nouns that name several things at once: "slice the apple and the banana, then
# put the fruit on the plate" puts both there (the things of that sort named before).
collective: [fruit, meat, food, produce, veg, seafood, fish, cutlery, silverware, flatware,
             crockery, tableware, laundry, washing, stuff, shopping, groceries, dough]
# Verbs that are nouns too: after "and" or a comma they start a clause only when a verb
# phrase follows ("and butter the toast"), never on their own ("bread and butter").
nouns_too: [butter, cream, spoon, plate, juice, phone, call, text, email, mail, top, dust, form, shape, line, layer, roll,
            water, light, toast, store, park, pack, stack, hold, brush, glaze, season, bin,
            ring, tap, tip, pat, check, spot, rest, steam, grill, iron, press, tear, crack,
            drop, drink, dry, clean, clear, empty, heat, cut, mix, slice, mash, cover, seal,
            fold, break, fill, shake, snap, charge, spray, hook, punch, kill, stop, start, run,
            use, sort, dice, peel, trim, skin, filter, sieve, strain, squeeze, cook, feed, fly,
            play, dance, paint, draw, shower, fish, hand, set, place, pick, wash, file]
# "something to drink": what a thing is for names the thing ("a drink"); after a named
# thing ("some water to drink") it says nothing more.
purposes:
  drink: drink
  sip: drink
  eat: food
  snack on: snack
  nibble: snack
  munch on: snack
  read: reading material
  wear: clothing
  put on: clothing
  play with: toy
  write with: pen
  write on: paper
  sit on: chair
  lie on: bed
  wipe with: towel
  dry off with: towel
  cover myself with: blanket
  keep warm: blanket
