// The robots and their limits.
// @mode read
MATCH (r:Robot)
OPTIONAL MATCH (r)-[:AT]->(l:Location)
RETURN r.name AS name, l.name AS location, r.max_grip_force_n AS max_grip_force_n,
       r.max_velocity_mps AS max_velocity_mps,
       r.min_obstacle_distance_m AS min_obstacle_distance_m,
       r.max_payload_kg AS max_payload_kg,
       r.max_handling_temperature_c AS max_handling_temperature_c,
       properties(r) AS properties
ORDER BY name
