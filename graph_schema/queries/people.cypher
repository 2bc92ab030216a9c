// The people present and the room each is in.
// @mode read
MATCH (h:Human)
WHERE coalesce(h.present, true)
OPTIONAL MATCH (h)-[:AT|LOCATED_IN*1..3]->(room:Location {kind: 'room'})
WITH h, collect(room.name) AS rooms
RETURN h.name AS name, rooms[0] AS location, coalesce(h.moving, false) AS moving,
       h.role AS role
ORDER BY name
