// Every sensor with its status, when it last reported, and the types of the
// constraints it monitors (force, temperature, clearance, tilt, ...).
// @mode read
MATCH (s:Sensor)
OPTIONAL MATCH (s)-[:MONITORS]->(c:Constraint)
WITH s, collect(DISTINCT c.type) AS monitors
RETURN s.name AS name, s.type AS type, coalesce(s.status, 'ok') AS status,
       s.last_seen AS last_seen, coalesce(s.stale_after_s, 2.0) AS stale_after_s, monitors
ORDER BY name
