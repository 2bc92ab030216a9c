// Every relationship of the given nodes, either direction, with the node at the other
// end: one breadth-first step of GET /ekg/subgraph.
// @mode read
// @param names list  the frontier's node names
UNWIND $names AS nm
MATCH (n:Entity {name: nm})-[r]-(m:Entity)
RETURN type(r) AS type, startNode(r).name AS source, endNode(r).name AS target,
       properties(r) AS properties, m.name AS id,
       [l IN labels(m) WHERE l <> 'Entity'] AS labels, properties(m) AS node_properties
