// One node with the room it is in (through surfaces and containers) and its whole
// IS_A chain, nearest category first.
// @mode read
// @param name string  the node's name
MATCH (o:Entity {name: $name})
OPTIONAL MATCH cp = (o)-[:IS_A*1..12]->(c:Category)
WITH o, c, min(length(cp)) AS depth
ORDER BY depth, c.name
WITH o, [x IN collect(c.name) WHERE x IS NOT NULL] AS categories
OPTIONAL MATCH lp = (o)-[:ON_TOP_OF|INSIDE|LOCATED_IN|AT*1..8]->(room:Location {kind: 'room'})
WITH o, categories, room, lp
ORDER BY length(lp)
WITH o, categories, collect(room.name) AS rooms
RETURN o.name AS id, [l IN labels(o) WHERE l <> 'Entity'] AS labels,
       properties(o) AS properties, categories,
       CASE WHEN o:Location AND o.kind = 'room' THEN o.name ELSE rooms[0] END AS location
