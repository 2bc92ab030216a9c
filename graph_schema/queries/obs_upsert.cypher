// Apply observations of things perception may discover (objects, obstacles, people):
// a node the graph does not know yet is created with the row's label (a node with
// only the Entity label is one this query just created).
// @mode write
// @param rows list  [{entity, label: Object|Obstacle|Human, sensor_id, stamp, properties}]
UNWIND $rows AS row
MERGE (n:Entity {name: row.entity})
ON CREATE SET n.discovered_by = row.sensor_id, n.discovered_stamp = row.stamp
FOREACH (_ IN CASE WHEN size(labels(n)) = 1 AND row.label = 'Object' THEN [1] ELSE [] END |
  SET n:Object)
FOREACH (_ IN CASE WHEN size(labels(n)) = 1 AND row.label = 'Obstacle' THEN [1] ELSE [] END |
  SET n:Obstacle)
FOREACH (_ IN CASE WHEN size(labels(n)) = 1 AND row.label = 'Human' THEN [1] ELSE [] END |
  SET n:Human)
SET n += row.properties
RETURN count(n) AS applied
