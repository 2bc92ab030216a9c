// Create scene nodes: every node gets the technical label Entity and one domain label.
// Labels cannot be parameters in Cypher, so each whitelisted label has its own branch.
// @mode write
// @param rows list  [{label, properties: {name, ...}}]; label from the schema whitelist
UNWIND $rows AS row
CREATE (n:Entity)
SET n += row.properties
FOREACH (_ IN CASE WHEN row.label = 'Location' THEN [1] ELSE [] END | SET n:Location)
FOREACH (_ IN CASE WHEN row.label = 'Object' THEN [1] ELSE [] END | SET n:Object)
FOREACH (_ IN CASE WHEN row.label = 'Category' THEN [1] ELSE [] END | SET n:Category)
FOREACH (_ IN CASE WHEN row.label = 'Robot' THEN [1] ELSE [] END | SET n:Robot)
FOREACH (_ IN CASE WHEN row.label = 'Human' THEN [1] ELSE [] END | SET n:Human)
FOREACH (_ IN CASE WHEN row.label = 'Obstacle' THEN [1] ELSE [] END | SET n:Obstacle)
FOREACH (_ IN CASE WHEN row.label = 'Sensor' THEN [1] ELSE [] END | SET n:Sensor)
FOREACH (_ IN CASE WHEN row.label = 'Task' THEN [1] ELSE [] END | SET n:Task)
FOREACH (_ IN CASE WHEN row.label = 'Action' THEN [1] ELSE [] END | SET n:Action)
FOREACH (_ IN CASE WHEN row.label = 'Constraint' THEN [1] ELSE [] END | SET n:Constraint)
FOREACH (_ IN CASE WHEN row.label = 'Execution' THEN [1] ELSE [] END | SET n:Execution)
FOREACH (_ IN CASE WHEN row.label = 'Hazard' THEN [1] ELSE [] END | SET n:Hazard)
RETURN count(n) AS nodes
