// Derive the clearance and blocked flag of every corridor touching the given
// locations: the free width minus the diameter of every active obstacle in it;
// blocked when closed or when what is left is below the robot's minimum obstacle
// distance (the default when no robot exists). Starts from the locations through the
// name index, so an obstacle costs the same in a flat and in a 1,000-room building.
// The obstacles are listed by name: the same graph, however it was built.
// @mode write
// @param locations list  names of the locations whose corridors to recompute
// @param default_min_distance_m float  the minimum obstacle distance without a robot
OPTIONAL MATCH (robot:Robot)
WITH coalesce(min(robot.min_obstacle_distance_m), $default_min_distance_m) AS min_d
UNWIND $locations AS name
MATCH (:Entity:Location {name: name})-[c:CONNECTED_TO]-(:Location)
WITH DISTINCT min_d, c
WITH min_d, c, startNode(c) AS a, endNode(c) AS b
OPTIONAL MATCH (o:Obstacle)
WHERE o.active = true AND o.between IS NOT NULL AND a.name IN o.between AND b.name IN o.between
WITH a, b, c, min_d, o
ORDER BY o.name
WITH a, b, c, min_d, sum(coalesce(o.radius_m, 0.0) * 2.0) AS taken, collect(o.name) AS names
SET c.clearance_m = c.base_clearance_m - taken,
    c.blocked = coalesce(c.closed, false) OR (c.base_clearance_m - taken) < min_d,
    c.obstacles = names
RETURN a.name AS source, b.name AS target, c.clearance_m AS clearance_m, c.blocked AS blocked,
       names AS obstacles, min_d AS min_distance_m
