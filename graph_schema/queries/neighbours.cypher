// Every relationship of the given nodes, either direction, with the name of the node
// at the other end: one breadth-first step of GET /ekg/subgraph (node properties are
// fetched once at the end with nodes_by_name, not once per relationship).
// @mode read
// @param names list  the frontier's node names
UNWIND $names AS nm
MATCH (n:Entity {name: nm})-[r]-(m:Entity)
RETURN type(r) AS type, startNode(r).name AS source, endNode(r).name AS target,
       properties(r) AS properties, m.name AS id
