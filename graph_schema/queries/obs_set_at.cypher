// Replace where an agent or obstacle is: delete its AT relationships, then create one
// to each target (none: it is nowhere, e.g. a cleared obstacle or a person who left).
// @mode write
// @param rows list  [{entity, targets: [location names]}]
UNWIND $rows AS row
MATCH (n:Entity {name: row.entity})
OPTIONAL MATCH (n)-[old:AT]->()
DELETE old
WITH DISTINCT n, row
UNWIND row.targets AS target
MATCH (l:Entity {name: target})
CREATE (n)-[:AT]->(l)
RETURN count(l) AS placed
