// Indexes and constraints of the EKG (Neo4j 5 dialect). Names are unique graph-wide.
CREATE CONSTRAINT entity_name IF NOT EXISTS FOR (n:Entity) REQUIRE n.name IS UNIQUE
CREATE INDEX location_name IF NOT EXISTS FOR (n:Location) ON (n.name)
CREATE INDEX object_name IF NOT EXISTS FOR (n:Object) ON (n.name)
CREATE INDEX category_name IF NOT EXISTS FOR (n:Category) ON (n.name)
CREATE INDEX action_name IF NOT EXISTS FOR (n:Action) ON (n.name)
CREATE INDEX sensor_topic IF NOT EXISTS FOR (n:Sensor) ON (n.topic)
