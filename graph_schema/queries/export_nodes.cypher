// Every node with its labels and properties (scene export).
// @mode read
MATCH (n:Entity)
RETURN n.name AS id, [l IN labels(n) WHERE l <> 'Entity'] AS labels, properties(n) AS properties
ORDER BY id
