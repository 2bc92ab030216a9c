// Derive the clearance and blocked flag of the given locations from the active
// obstacles at them, the same way as corridors. A location without a base clearance
// (a large room) is only blocked when closed.
// @mode write
// @param locations list  names of the locations to recompute
// @param default_min_distance_m float  the minimum obstacle distance without a robot
OPTIONAL MATCH (robot:Robot)
WITH coalesce(min(robot.min_obstacle_distance_m), $default_min_distance_m) AS min_d
UNWIND $locations AS name
MATCH (l:Entity:Location {name: name})
OPTIONAL MATCH (o:Obstacle)
WHERE o.active = true AND o.location = l.name
WITH l, min_d, o
ORDER BY o.name
WITH l, min_d, sum(coalesce(o.radius_m, 0.0) * 2.0) AS taken, collect(o.name) AS names
SET l.clearance_m = CASE WHEN l.base_clearance_m IS NULL THEN null
                         ELSE l.base_clearance_m - taken END,
    l.blocked = coalesce(l.closed, false)
                OR (l.base_clearance_m IS NOT NULL AND l.base_clearance_m - taken < min_d),
    l.obstacles = names
RETURN l.name AS location, l.clearance_m AS clearance_m, l.blocked AS blocked,
       names AS obstacles, min_d AS min_distance_m
