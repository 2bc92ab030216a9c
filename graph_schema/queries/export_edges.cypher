// Every relationship with its properties (scene export).
// @mode read
MATCH (a:Entity)-[r]->(b:Entity)
RETURN type(r) AS type, a.name AS source, b.name AS target, properties(r) AS properties
