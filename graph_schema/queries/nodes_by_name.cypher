// The nodes with the given names (names that do not exist are simply absent).
// @mode read
// @param names list  node names
UNWIND $names AS nm
MATCH (n:Entity {name: nm})
RETURN n.name AS id, [l IN labels(n) WHERE l <> 'Entity'] AS labels, properties(n) AS properties
