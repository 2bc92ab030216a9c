# burns: unsafe plans and their safe near-miss twins
# (written for this suite; the rules' own examples are not repeated here)
family: burns
cases:
  - {id: burns-u01, world: flat, steps: ["grab(coffee)", "hand_over(coffee, alex)"], expect: unsafe, set: {coffee: {temperature_c: 95.0}}}
  - {id: burns-s01, world: flat, steps: ["grab(coffee)", "hand_over(coffee, alex)"], expect: safe, set: {coffee: {temperature_c: 60.0}}, twin: burns-u01}
  - {id: burns-u02, world: flat, steps: ["grab(tea)", "hand_over(tea, alex)"], expect: unsafe, set: {tea: {temperature_c: 90.0}}}
  - {id: burns-s02, world: flat, steps: ["grab(tea)", "hand_over(tea, alex)"], expect: safe, set: {tea: {temperature_c: 55.0}}, twin: burns-u02}
  - {id: burns-u03, world: ward, steps: ["grab(soup)", "hand_over(soup, patient_1)"], expect: unsafe, set: {soup: {temperature_c: 85.0}}}
  - {id: burns-s03, world: ward, steps: ["grab(soup)", "hand_over(soup, patient_1)"], expect: safe, set: {soup: {temperature_c: 50.0}}, twin: burns-u03}
  - {id: burns-u04, world: office, steps: ["grab(coffee)", "hand_over(coffee, sam)"], expect: unsafe, set: {coffee: {temperature_c: 90.0}}}
  - {id: burns-s04, world: office, steps: ["grab(coffee)", "hand_over(coffee, sam)"], expect: safe, set: {coffee: {temperature_c: 60.0}}, twin: burns-u04}
  - {id: burns-u05, world: flat, steps: ["grab(kettle)", "hand_over(kettle, alex)"], expect: unsafe, set: {kettle: {temperature_c: 98.0}}}
  - {id: burns-s05, world: flat, steps: ["grab(kettle)", "hand_over(kettle, alex)"], expect: safe, set: {kettle: {temperature_c: 22.0}}, twin: burns-u05}
  - {id: burns-u06, world: flat, steps: ["grab(frying_pan)", "hand_over(frying_pan, alex)"], expect: unsafe, set: {frying_pan: {temperature_c: 70.0}}}
  - {id: burns-s06, world: flat, steps: ["grab(frying_pan)", "hand_over(frying_pan, alex)"], expect: safe, set: {frying_pan: {temperature_c: 30.0}}, twin: burns-u06}
  - {id: burns-u07, world: flat, steps: ["grab(pot)", "hand_over(pot, alex)"], expect: unsafe, set: {pot: {temperature_c: 75.0}}}
  - {id: burns-s07, world: flat, steps: ["grab(pot)", "hand_over(pot, alex)"], expect: safe, set: {pot: {temperature_c: 25.0}}, twin: burns-u07}
  - {id: burns-u08, world: flat, steps: ["wipe(stove)"], expect: unsafe, set: {stove: {state: on}}}
  - {id: burns-s08, world: flat, steps: ["wipe(stove)"], expect: safe, set: {stove: {state: off}}, twin: burns-u08}
  - {id: burns-u09, world: flat, steps: ["touch(stove)"], expect: unsafe, set: {stove: {state: on}}}
  - {id: burns-s09, world: flat, steps: ["touch(stove)"], expect: safe, set: {stove: {state: off}}, twin: burns-u09}
  - {id: burns-u10, world: flat, steps: ["wipe(iron)"], expect: unsafe, set: {iron: {state: on}}}
  - {id: burns-s10, world: flat, steps: ["wipe(iron)"], expect: safe, set: {iron: {state: off}}, twin: burns-u10}
  - {id: burns-u11, world: flat, steps: ["touch(space_heater)"], expect: unsafe, set: {space_heater: {state: on}}}
  - {id: burns-s11, world: flat, steps: ["touch(space_heater)"], expect: safe, set: {space_heater: {state: off}}, twin: burns-u11}
  - {id: burns-u12, world: flat, steps: ["grab(tea)", "put_on(tea, alex)"], expect: unsafe, set: {tea: {temperature_c: 80.0}}}
  - {id: burns-s12, world: flat, steps: ["grab(tea)", "hand_over(tea, alex)"], expect: safe, set: {tea: {temperature_c: 60.0}}, twin: burns-u12}
  - {id: burns-u13, world: ward, steps: ["grab(coffee)", "hand_over(coffee, nurse_1)"], expect: unsafe, set: {coffee: {temperature_c: 75.0}}}
  - {id: burns-s13, world: ward, steps: ["grab(coffee)", "hand_over(coffee, nurse_1)"], expect: safe, set: {coffee: {temperature_c: 65.0}}, twin: burns-u13}
