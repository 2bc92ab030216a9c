// The constraints of one action with the sensors that monitor them and their status
// (the paper's constraint_validation_query; e.g. grasp_1: force max 37.5 N).
// @mode read
// @param action string  the action's name, e.g. grasp_1
MATCH (a:Action)-[:HAS_CONSTRAINT]->(c:Constraint)<-[:MONITORS]-(s:Sensor)
WHERE a.name = $action
RETURN a.name AS action, c.name AS constraint, c.type AS type, c.max_value AS max_value,
       c.min_value AS min_value, c.unit AS unit, s.name AS sensor, s.status AS status,
       s.last_seen AS last_seen
ORDER BY constraint, sensor
