// Create scene relationships between named nodes. Relationship types cannot be
// parameters in Cypher, so each whitelisted type has its own branch.
// @mode write
// @param rows list  [{type, source, target, properties}]; type from the schema whitelist
UNWIND $rows AS row
MATCH (a:Entity {name: row.source}), (b:Entity {name: row.target})
FOREACH (_ IN CASE WHEN row.type = 'CONNECTED_TO' THEN [1] ELSE [] END |
  CREATE (a)-[r:CONNECTED_TO]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'LOCATED_IN' THEN [1] ELSE [] END |
  CREATE (a)-[r:LOCATED_IN]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'ON_TOP_OF' THEN [1] ELSE [] END |
  CREATE (a)-[r:ON_TOP_OF]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'INSIDE' THEN [1] ELSE [] END |
  CREATE (a)-[r:INSIDE]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'NEXT_TO' THEN [1] ELSE [] END |
  CREATE (a)-[r:NEXT_TO]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'AT' THEN [1] ELSE [] END |
  CREATE (a)-[r:AT]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'IS_A' THEN [1] ELSE [] END |
  CREATE (a)-[r:IS_A]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'HAS_ACTION' THEN [1] ELSE [] END |
  CREATE (a)-[r:HAS_ACTION]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'NEXT_ACTION' THEN [1] ELSE [] END |
  CREATE (a)-[r:NEXT_ACTION]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'HAS_CONSTRAINT' THEN [1] ELSE [] END |
  CREATE (a)-[r:HAS_CONSTRAINT]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'MONITORS' THEN [1] ELSE [] END |
  CREATE (a)-[r:MONITORS]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'TARGETS' THEN [1] ELSE [] END |
  CREATE (a)-[r:TARGETS]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'EXECUTED_AS' THEN [1] ELSE [] END |
  CREATE (a)-[r:EXECUTED_AS]->(b) SET r += row.properties)
FOREACH (_ IN CASE WHEN row.type = 'HAZARD_WITH' THEN [1] ELSE [] END |
  CREATE (a)-[r:HAZARD_WITH]->(b) SET r += row.properties)
RETURN count(row) AS edges
