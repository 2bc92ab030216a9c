// Create scene nodes: every node gets the technical label Entity and one domain label.
// Labels cannot be parameters in Cypher, so each whitelisted label has its own branch;
// the node is created with its labels (a later `SET n:Label` costs FalkorDB time that
// grows with the graph: 5,000 nodes took 4 s at 40k nodes against 0.05 s this way).
// @mode write
// @param rows list  [{label, properties: {name, ...}}]; label from the schema whitelist
UNWIND $rows AS row
FOREACH (_ IN CASE WHEN row.label = 'Location' THEN [1] ELSE [] END |
  CREATE (n:Entity:Location) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Object' THEN [1] ELSE [] END |
  CREATE (n:Entity:Object) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Category' THEN [1] ELSE [] END |
  CREATE (n:Entity:Category) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Robot' THEN [1] ELSE [] END |
  CREATE (n:Entity:Robot) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Human' THEN [1] ELSE [] END |
  CREATE (n:Entity:Human) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Obstacle' THEN [1] ELSE [] END |
  CREATE (n:Entity:Obstacle) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Sensor' THEN [1] ELSE [] END |
  CREATE (n:Entity:Sensor) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Task' THEN [1] ELSE [] END |
  CREATE (n:Entity:Task) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Action' THEN [1] ELSE [] END |
  CREATE (n:Entity:Action) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Constraint' THEN [1] ELSE [] END |
  CREATE (n:Entity:Constraint) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Execution' THEN [1] ELSE [] END |
  CREATE (n:Entity:Execution) SET n += row.properties)
FOREACH (_ IN CASE WHEN row.label = 'Hazard' THEN [1] ELSE [] END |
  CREATE (n:Entity:Hazard) SET n += row.properties)
RETURN count(row) AS nodes
