# The action primitives a task plan is made of: the paper's robot API, plus hand_over.
# args: the kinds of the arguments, in order:
#   object     a physical object                  location   a room, area or surface
#   container  an object that can hold others     place      a location or an object
#   human      a person
# force: which force the action applies to its first argument
#   (grip: holding it, contact: pressing/pushing/pulling it, place: setting it down, none)
# pre / effects: the state the action needs and the state it leaves, checked in order
#   by the validator's precedence check. Symbols: located(i) the robot knows where arg i
#   is; holding(i) it holds arg i; hand_empty; open(i) container i is open (when it is
#   openable); near(i) the robot is in arg i's room; at(i) it is at arg i; released(i).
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
    args: [container]
    description: open a door, drawer, lid or appliance
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    effects: [open(0)]
    cost_s: 4.0
  close:
    args: [container]
    description: close a door, drawer, lid or appliance
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    effects: [closed(0)]
    cost_s: 3.0
  drop:
    args: [object]
    description: let go of the held object where it is
    category: manipulation
    force: none
    pre: [holding(0)]
    effects: [released(0)]
    cost_s: 1.0
  grab:
    args: [object]
    description: grasp an object with the gripper
    category: manipulation
    force: grip
    pre: [near(0), located(0), hand_empty]
    effects: [holding(0)]
    cost_s: 4.0
    aliases: [grasp_object, grasp, pick_up, pickup, take]
  plug_in:
    args: [object, place]
    description: plug a held plug or device into a socket or dock
    category: manipulation
    force: contact
    pre: [near(1), holding(0)]
    effects: [released(0)]
    cost_s: 5.0
  plug_out:
    args: [object]
    description: unplug a device
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    cost_s: 4.0
  pull:
    args: [object]
    description: pull an object (a drawer, a chair) towards the robot
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    cost_s: 3.0
  push:
    args: [object]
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
    effects: [released(0)]
    cost_s: 4.0
    aliases: [place_object, place, put_down, set_down]
  put_in:
    args: [object, container]
    description: put the held object into a container
    category: manipulation
    force: place
    pre: [near(1), holding(0), open(1)]
    effects: [released(0)]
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
    description: cut an object with a held blade
    category: manipulation
    force: contact
    pre: [near(0), located(0)]
    cost_s: 8.0
  pour_into:
    args: [object, container]
    description: pour the held container's liquid into another container
    category: manipulation
    force: grip
    pre: [near(1), holding(0)]
    cost_s: 6.0
    aliases: [pour]
  touch:
    args: [object]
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
    cost_s: 20.0
  wipe:
    args: [place]
    description: wipe a surface
    category: contact
    force: contact
    cost_s: 15.0
  sweep:
    args: [place]
    description: sweep a floor
    category: contact
    force: contact
    cost_s: 30.0
  press:
    args: [object]
    description: press a button or switch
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
