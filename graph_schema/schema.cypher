// Indexes of the EKG (FalkorDB dialect: one statement a line, no IF NOT EXISTS;
// "already indexed" is not an error when the schema is applied again).
// Every node carries the technical label Entity, so a lookup by name uses one index
// whatever the node's domain label.
CREATE INDEX FOR (n:Entity) ON (n.name)
CREATE INDEX FOR (n:Location) ON (n.name)
CREATE INDEX FOR (n:Object) ON (n.name)
CREATE INDEX FOR (n:Category) ON (n.name)
CREATE INDEX FOR (n:Action) ON (n.name)
CREATE INDEX FOR (n:Sensor) ON (n.topic)
