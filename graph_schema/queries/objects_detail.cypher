// Nodes with the room each is in (through surfaces and containers), its whole IS_A
// chain nearest first, the container it is inside, if any, and how it is placed
// (the relationship and what it stands on, is inside or is at).
// @mode read
// @param names list  node names
UNWIND $names AS name
MATCH (o:Entity {name: name})
OPTIONAL MATCH cp = (o)-[:IS_A*1..12]->(c:Category)
WITH o, c, min(length(cp)) AS depth
ORDER BY depth, c.name
WITH o, [x IN collect(c.name) WHERE x IS NOT NULL] AS categories
OPTIONAL MATCH lp = (o)-[:ON_TOP_OF|INSIDE|LOCATED_IN|AT*1..8]->(room:Location {kind: 'room'})
WITH o, categories, room, lp
ORDER BY length(lp)
WITH o, categories, collect(room.name) AS rooms
OPTIONAL MATCH (o)-[:INSIDE]->(holder:Entity)
OPTIONAL MATCH (o)-[pl:ON_TOP_OF|INSIDE|LOCATED_IN|AT]->(p:Entity)
WITH o, categories, rooms, holder, collect([type(pl), p.name]) AS placements
RETURN o.name AS id, [l IN labels(o) WHERE l <> 'Entity'] AS labels,
       properties(o) AS properties, categories,
       CASE WHEN o:Location AND o.kind = 'room' THEN o.name ELSE rooms[0] END AS location,
       holder.name AS holder, placements[0][0] AS placement, placements[0][1] AS placed
