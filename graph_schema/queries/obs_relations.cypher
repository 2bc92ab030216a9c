// Apply relation observations. A placement (LOCATED_IN, ON_TOP_OF, INSIDE) replaces
// the entity's previous placement; NEXT_TO and AT are added or removed one by one.
// Ingest keeps one row per (entity, placement) or (entity, type, target), so rows of a
// batch never touch the same relationship. Types are whitelisted before they get here.
// @mode write
// @param rows list  [{entity, type, target, remove, exclusive}]
UNWIND $rows AS row
MATCH (n:Entity {name: row.entity}), (t:Entity {name: row.target})
OPTIONAL MATCH (n)-[old]->(x:Entity)
WHERE (row.exclusive AND NOT row.remove AND type(old) IN ['LOCATED_IN', 'ON_TOP_OF', 'INSIDE'])
   OR (row.remove AND type(old) = row.type AND x.name = row.target)
DELETE old
WITH DISTINCT n, t, row
FOREACH (_ IN CASE WHEN NOT row.remove AND row.type = 'LOCATED_IN' THEN [1] ELSE [] END |
  MERGE (n)-[:LOCATED_IN]->(t))
FOREACH (_ IN CASE WHEN NOT row.remove AND row.type = 'ON_TOP_OF' THEN [1] ELSE [] END |
  MERGE (n)-[:ON_TOP_OF]->(t))
FOREACH (_ IN CASE WHEN NOT row.remove AND row.type = 'INSIDE' THEN [1] ELSE [] END |
  MERGE (n)-[:INSIDE]->(t))
FOREACH (_ IN CASE WHEN NOT row.remove AND row.type = 'NEXT_TO' THEN [1] ELSE [] END |
  MERGE (n)-[:NEXT_TO]->(t))
FOREACH (_ IN CASE WHEN NOT row.remove AND row.type = 'AT' THEN [1] ELSE [] END |
  MERGE (n)-[:AT]->(t))
RETURN count(row) AS applied
