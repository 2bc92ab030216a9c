// Apply observations to nodes that must already exist (robot state, sensor status,
// proximity): set the observed properties.
// @mode write
// @param rows list  [{entity, properties}]
UNWIND $rows AS row
MATCH (n:Entity {name: row.entity})
SET n += row.properties
RETURN count(n) AS applied
