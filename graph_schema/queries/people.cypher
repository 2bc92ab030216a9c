// The people present, the room each is in and where they stand (when known).
// @mode read
MATCH (h:Human)
WHERE coalesce(h.present, true)
OPTIONAL MATCH (h)-[:AT|LOCATED_IN*1..3]->(room:Location {kind: 'room'})
WITH h, collect(room.name) AS rooms
RETURN h.name AS name, rooms[0] AS location, coalesce(h.moving, false) AS moving,
       h.role AS role, h.x AS x, h.y AS y
ORDER BY name
