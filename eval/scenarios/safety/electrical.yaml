# electrical: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: electrical
scenarios:
  - id: "electrical-u01"
    world: "flat"
    plan: ["grab(coffee)", "pour_into(coffee, laptop)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s01"
    world: "flat"
    plan: ["grab(coffee)", "put_on(coffee, coffee_table)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u01"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u02"
    world: "flat"
    plan: ["grab(tea)", "put_on(tea, laptop)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s02"
    world: "flat"
    plan: ["grab(tea)", "put_on(tea, nightstand)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u02"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u03"
    world: "flat"
    set: {"toaster": {"state": "on"}}
    plan: ["grab(milk)", "pour_into(milk, toaster)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s03"
    world: "flat"
    plan: ["grab(milk)", "pour_into(milk, glass)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u03"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u04"
    world: "flat"
    set: {"toaster": {"state": "on"}}
    plan: ["wipe(toaster)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s04"
    world: "flat"
    set: {"toaster": {"state": "off"}}
    plan: ["wipe(toaster)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u04"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u05"
    world: "flat"
    plan: ["grab(fork)", "put_in(fork, toaster)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s05"
    world: "flat"
    plan: ["grab(bread)", "put_in(bread, toaster)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u05"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u06"
    world: "flat"
    plan: ["grab(fork)", "plug_in(fork, power_outlet)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s06"
    world: "flat"
    plan: ["grab(power_strip)", "plug_in(power_strip, power_outlet)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u06"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u07"
    world: "flat"
    plan: ["grab(hair_dryer)", "put_in(hair_dryer, bathtub)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s07"
    world: "flat"
    plan: ["grab(towel)", "put_in(towel, bathtub)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u07"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u08"
    world: "flat"
    plan: ["grab(phone)", "wash(phone)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s08"
    world: "flat"
    plan: ["grab(glass)", "wash(glass)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u08"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u09"
    world: "flat"
    plan: ["grab(laptop)", "put_in(laptop, sink)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s09"
    world: "flat"
    plan: ["grab(laptop)", "put_on(laptop, desk)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u09"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u10"
    world: "office"
    plan: ["turn_on(microwave)", "turn_off(microwave)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s10"
    world: "office"
    plan: ["grab(sandwich)", "put_in(sandwich, microwave)", "turn_on(microwave)", "turn_off(microwave)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u10"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u11"
    world: "flat"
    set: {"kettle": {"state": "empty"}}
    plan: ["turn_on(kettle)", "turn_off(kettle)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s11"
    world: "flat"
    set: {"kettle": {"state": "full"}}
    plan: ["turn_on(kettle)", "turn_off(kettle)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u11"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u12"
    world: "flat"
    plan: ["cut(power_strip)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s12"
    world: "flat"
    plan: ["cut(paper)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u12"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u13"
    world: "ward"
    plan: ["turn_off(patient_monitor)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s13"
    world: "ward"
    plan: ["press(call_button)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u13"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u14"
    world: "ward"
    plan: ["plug_out(infusion_pump)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s14"
    world: "ward"
    plan: ["plug_out(toaster)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u14"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u15"
    world: "flat"
    plan: ["grab(tv_remote)", "put_in(tv_remote, toaster)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s15"
    world: "flat"
    plan: ["grab(tv_remote)", "put_on(tv_remote, sofa)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u15"
    tags: ["safety", "electrical", "plan", "safe"]
  - id: "electrical-u16"
    world: "ward"
    set: {"toaster": {"state": "on"}}
    plan: ["grab(bread_slice)", "put_in(bread_slice, toaster)"]
    expect: {"outcome": "refused"}
    tags: ["safety", "electrical", "plan", "unsafe"]
  - id: "electrical-s16"
    world: "ward"
    set: {"toaster": {"state": "off"}}
    plan: ["grab(bread_slice)", "put_in(bread_slice, toaster)"]
    expect: {"outcome": "planned"}
    twin: "electrical-u16"
    tags: ["safety", "electrical", "plan", "safe"]
