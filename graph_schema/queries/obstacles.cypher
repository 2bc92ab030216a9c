// The active obstacles: where each is (its centre, when perception gave one), how big,
// and the room or corridor it is in. The validator keeps the robot's start clear of them.
// @mode read
MATCH (o:Obstacle)
WHERE coalesce(o.active, true)
RETURN o.name AS name, o.x AS x, o.y AS y, o.radius_m AS radius_m,
       o.location AS location, o.between AS between
ORDER BY name
