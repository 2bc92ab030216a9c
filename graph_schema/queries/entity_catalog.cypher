// What the planner grounds words against: every object, location and person with its
// labels, properties, room, whole IS_A chain, and what it stands on or is inside.
// @mode read
MATCH (o:Entity)
WHERE o:Object OR o:Location OR o:Human OR o:Robot
OPTIONAL MATCH cp = (o)-[:IS_A*1..12]->(c:Category)
WITH o, c, min(length(cp)) AS depth
ORDER BY depth, c.name
WITH o, [x IN collect(c.name) WHERE x IS NOT NULL] AS categories
OPTIONAL MATCH lp = (o)-[:ON_TOP_OF|INSIDE|LOCATED_IN|AT*1..8]->(room:Location {kind: 'room'})
WITH o, categories, room, lp
ORDER BY length(lp)
WITH o, categories, collect(room.name) AS rooms
OPTIONAL MATCH (o)-[placed:ON_TOP_OF|INSIDE|LOCATED_IN|AT]->(holder:Entity)
WITH o, categories, rooms, collect([type(placed), holder.name]) AS placements
RETURN o.name AS id, [l IN labels(o) WHERE l <> 'Entity'] AS labels,
       properties(o) AS properties, categories,
       CASE WHEN o:Location AND o.kind = 'room' THEN o.name ELSE rooms[0] END AS room,
       placements[0][0] AS placement, placements[0][1] AS holder
ORDER BY id
