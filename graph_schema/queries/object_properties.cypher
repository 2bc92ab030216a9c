// The safety-relevant properties of one object (the paper's object_properties_query:
// the mug is fragility 0.7, ceramic, upright, empty).
// @mode read
// @param name string  the object's name, e.g. mug
MATCH (o:Entity:Object {name: $name})
RETURN o.name AS name, o.fragility AS fragility, o.material AS material,
       o.weight_kg AS weight_kg, o.max_force_n AS max_force_n,
       o.temperature_c AS temperature_c, o.max_temperature_c AS max_temperature_c,
       o.max_tilt_deg AS max_tilt_deg, o.orientation AS orientation, o.state AS state
