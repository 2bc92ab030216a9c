// Every relationship of the given nodes, either direction, with the node at the other
// end: one breadth-first step of GET /ekg/subgraph. The labels and properties of a
// neighbour come along unless the caller already has them (`known`), so a 2-hop
// subgraph needs two queries and no node is sent twice over the steps.
// @mode read
// @param names list  the frontier's node names
// @param known list  names whose labels and properties the caller already has
UNWIND $names AS nm
MATCH (n:Entity {name: nm})-[r]-(m:Entity)
WITH r, m, m.name IN $known AS known
RETURN type(r) AS type, startNode(r).name AS source, endNode(r).name AS target,
       properties(r) AS properties, m.name AS id,
       CASE WHEN known THEN null ELSE [l IN labels(m) WHERE l <> 'Entity'] END AS labels,
       CASE WHEN known THEN null ELSE properties(m) END AS node_properties
