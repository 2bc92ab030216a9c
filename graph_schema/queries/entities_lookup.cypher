// What observation ingest needs to know about the entities a batch names: labels,
// limits (critical thresholds) and where an obstacle was before.
// @mode read
// @param names list  entity names
UNWIND $names AS nm
MATCH (n:Entity {name: nm})
RETURN n.name AS name, [l IN labels(n) WHERE l <> 'Entity'] AS labels,
       n.max_force_n AS max_force_n, n.max_grip_force_n AS max_grip_force_n,
       n.max_temperature_c AS max_temperature_c, n.between AS between, n.location AS location,
       n.kind AS kind
