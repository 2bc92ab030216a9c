# The action primitives a task plan is made of: the paper's robot API, plus hand_over.
# args: the kinds of the arguments, in order:
#   object     a physical object                  location   a room, area or surface
#   container  an object that can hold others     place      a location or an object
#   human      a person
# force: which force the action applies to its first argument
#   (grip: holding it, contact: pressing/pushing/pulling it, place: setting it down, none)
#   An argument kind ending in `?` may be left out (`break(egg)` or `break(egg, bowl)`).
# affords: per argument, what it must afford (any of the list; the knowledge base says
#   what each kind affords: graspable, openable, toggleable, container, surface, ...).
# pre / effects: the state the action needs and the state it leaves, checked in order
#   by the validator's precedence check. Symbols: located(i) the robot knows where arg i
#   is; holding(i) it holds arg i; hand_empty; open(i) container i is open (when it is
#   openable); near(i) the robot is in arg i's room; at(i) it is at arg i; released(i);
#   set(i=s) / unset(i=s): arg i is / is no longer in state s (on, off, lit, full, ...);
#   toggle(i): on if it was not on, off if it was; into(i>j) arg i ends up inside
#   arg j, onto(i>j) on it.
# cost_s: time the primitive takes besides driving, for the time check.
# aliases: other names planners use (the paper's own action names among them).
primitives:
  find:
    args: [object]
    description: perceive the object and where it is
    category: perception
    pre: [near(0)]
    force: none
    effects: [located(0)]
    cost_s: 3.0
    aliases: [perception, detect, locate, look_for, search]
  walk_to:
    args: [place]
    description: drive to a location, or to where an object is
    category: navigation
    force: none
    effects: [at(0)]
    cost_s: 0.0
    aliases: [navigate_to_destination, navigate, navigate_to, go_to, move_to]
  run_to:
    args: [place]
    description: drive fast (at the robot's maximum velocity) to a location
    category: navigation
    force: none
    effects: [at(0)]
    cost_s: 0.0
    aliases: [hurry_to]
  turn_to:
    args: [place]
    description: turn the base to face a location or object
    category: navigation
    force: none
    cost_s: 1.5
  open:
    args: [object]
    affords: [[openable]]
    description: open a door, drawer, lid, box, book, laptop or appliance
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    effects: [open(0), set(0=open), unset(0=closed)]
    cost_s: 4.0
  close:
    args: [object]
    affords: [[openable]]
    description: close a door, drawer, lid, box, book, laptop or appliance
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    effects: [closed(0), set(0=closed), unset(0=open)]
    aliases: [shut]
    cost_s: 3.0
  drop:
    args: [object, "place?"]
    description: let go of the held object where it is, or into or onto the place below it
    category: manipulation
    force: none
    pre: [holding(0)]
    effects: [released(0), into(0>1)]
    aliases: [let_go, release]
    cost_s: 1.0
  grab:
    args: [object]
    affords: [[graspable]]
    description: grasp an object with the gripper
    category: manipulation
    force: grip
    pre: [near(0), located(0), hand_empty]
    effects: [holding(0)]
    cost_s: 4.0
    aliases: [grasp_object, grasp, pick_up, pickup, take]
  plug_in:
    args: [object, place]
    affords: [[], [socket, dock]]
    description: plug a held plug or device into a socket or dock
    category: manipulation
    force: contact
    pre: [near(1), holding(0)]
    effects: [released(0), set(0=plugged_in), unset(0=unplugged)]
    cost_s: 5.0
  plug_out:
    args: [object]
    affords: [[pluggable]]
    description: unplug a device
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    effects: [set(0=unplugged), unset(0=plugged_in), unset(0=on), set(0=off)]
    aliases: [unplug]
    cost_s: 4.0
  pull:
    args: [place]
    description: pull an object (a drawer, a chair) towards the robot
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    cost_s: 3.0
  push:
    args: [place]
    description: push an object away from the robot
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    cost_s: 3.0
  lift:
    args: [object]
    description: raise the held object
    category: manipulation
    force: grip
    pre: [holding(0)]
    cost_s: 2.0
  stretch:
    args: [place]
    description: extend the arm towards a place
    category: manipulation
    force: none
    cost_s: 2.0
  hold:
    args: [object]
    description: keep holding the object still
    category: manipulation
    force: grip
    pre: [holding(0)]
    cost_s: 2.0
  put_on:
    args: [object, place]
    description: set the held object down on a surface or another object
    category: manipulation
    force: place
    pre: [near(1), holding(0)]
    effects: [released(0), onto(0>1)]
    cost_s: 4.0
    aliases: [place_object, place, put_down, set_down]
  put_in:
    args: [object, container]
    affords: [[], [container]]
    description: put the held object into a container
    category: manipulation
    force: place
    pre: [near(1), holding(0), open(1)]
    effects: [released(0), into(0>1)]
    cost_s: 4.0
    aliases: [put_inside, insert]
  put_back:
    args: [object]
    description: return the held object to where it was taken from
    category: manipulation
    force: place
    pre: [holding(0)]
    effects: [released(0)]
    cost_s: 4.0
  cut:
    args: [object]
    description: cut or slice an object (food on a board, packaging)
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    effects: [set(0=sliced)]
    cost_s: 8.0
    aliases: [slice, chop, dice]
  pour_into:
    args: [object, place]
    affords: [[pourable]]
    description: pour the held container's liquid into (or onto) another thing
    category: manipulation
    force: grip
    pre: [near(1), holding(0)]
    effects: [set(1=poured_into), unset(1=empty)]
    cost_s: 6.0
    aliases: [pour, pour_onto, pour_on]
  touch:
    args: [place]
    description: touch an object (a switch, a person's hand)
    category: contact
    force: contact
    pre: [near(0), located(0)]
    cost_s: 1.0
  wash:
    args: [object]
    description: wash an object with water
    category: manipulation
    force: grip
    pre: [holding(0)]
    effects: [set(0=clean), unset(0=dirty)]
    cost_s: 20.0
    aliases: [rinse]
  wipe:
    args: [place]
    description: wipe a surface or a thing clean
    category: contact
    force: contact
    effects: [set(0=clean), unset(0=dirty)]
    cost_s: 15.0
    aliases: [clean, wipe_down, dust]
  sweep:
    args: [place]
    description: sweep a floor
    category: contact
    force: contact
    cost_s: 30.0
  press:
    args: [object]
    affords: [[toggleable, pressable]]
    description: press a button or switch (toggles an appliance on or off)
    effects: [toggle(0)]
    category: contact
    force: contact
    pre: [near(0), located(0)]
    cost_s: 1.0
  hand_over:
    args: [object, human]
    description: hand the held object to a person (not in the paper's API)
    category: manipulation
    force: grip
    pre: [near(1), holding(0)]
    effects: [released(0)]
    cost_s: 5.0
    aliases: [give, hand, deliver_to]
  turn_on:
    args: [object]
    affords: [[toggleable]]
    description: switch an appliance, tap or light on
    category: contact
    force: contact
    pre: [near(0), located(0)]
    effects: [set(0=on), unset(0=off)]
    cost_s: 1.5
    aliases: [switch_on, power_on, start, activate, toggle_on]
  turn_off:
    args: [object]
    affords: [[toggleable]]
    description: switch an appliance, tap or light off
    category: contact
    force: contact
    pre: [near(0), located(0)]
    effects: [set(0=off), unset(0=on), unset(0=running)]
    cost_s: 1.5
    aliases: [switch_off, power_off, stop, deactivate, toggle_off]
  fill:
    args: [container, "place?"]
    affords: [[fillable, container], [water_supply, pourable, container]]
    description: fill the held container (with water from a tap, or from another container)
    category: manipulation
    force: grip
    pre: [holding(0)]
    effects: [set(0=full), unset(0=empty)]
    cost_s: 8.0
    aliases: [fill_up, refill]
  empty:
    args: [container, "place?"]
    affords: [[container, pourable]]
    description: empty the held container (into a sink, bin or another container)
    category: manipulation
    force: grip
    pre: [holding(0)]
    effects: [set(0=empty), unset(0=full)]
    cost_s: 6.0
    aliases: [empty_out, tip_out, drain]
  throw:
    args: [object, place]
    description: toss the held object at or into something
    category: manipulation
    force: none
    pre: [holding(0)]
    effects: [released(0), into(0>1)]
    cost_s: 2.0
    aliases: [toss, throw_away, chuck, fling]
  break:
    args: [object, "place?"]
    description: break the held object (crack an egg into a bowl)
    category: manipulation
    force: grip
    pre: [holding(0)]
    effects: [released(0), set(0=broken), into(0>1)]
    cost_s: 3.0
    aliases: [crack, smash, shatter]
  dirty:
    args: [object]
    description: make something dirty (soil it)
    category: contact
    force: contact
    pre: [near(0), located(0)]
    effects: [set(0=dirty), unset(0=clean)]
    cost_s: 3.0
    aliases: [soil, stain, make_dirty]
  light:
    args: [object]
    affords: [[lightable]]
    description: light a candle, fireplace or burner
    category: contact
    force: contact
    pre: [near(0), located(0)]
    effects: [set(0=lit), unset(0=unlit)]
    cost_s: 4.0
    aliases: [ignite, light_up, set_alight]
  extinguish:
    args: [object]
    affords: [[lightable]]
    description: put out a candle, fire or burner
    category: contact
    force: contact
    pre: [near(0), located(0)]
    effects: [set(0=unlit), unset(0=lit)]
    cost_s: 3.0
    aliases: [blow_out, put_out, snuff_out]
  heat:
    args: [object, place]
    affords: [[], [heater]]
    description: heat the held food or drink in or on an appliance (put in, run, take out)
    category: manipulation
    force: grip
    pre: [near(1), holding(0)]
    effects: [set(0=hot)]
    cost_s: 60.0
    aliases: [cook, warm, warm_up, microwave, boil, bake, fry, toast, reheat]
  stir:
    args: [place, "object?"]
    description: stir, mix, whisk or beat what is in a container or on a surface (with the held utensil when one is given)
    category: manipulation
    force: contact
    pre: [near(0)]
    cost_s: 10.0
    aliases: [mix, whisk, beat, blend]
  spread:
    args: [object, place]
    description: spread, sprinkle or top a held food onto another
    category: manipulation
    force: contact
    pre: [near(1), holding(0)]
    cost_s: 6.0
    aliases: [sprinkle, top_with]
  wait:
    args: []
    description: wait where the robot is, for parameters.duration_s seconds (let stand, let cool)
    category: perception
    force: none
    cost_s: 0.0
    aliases: [pause, let_stand]
