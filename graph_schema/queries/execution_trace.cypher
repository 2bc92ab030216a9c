// One execution trace the bridge recorded, with what its actions acted on.
// @mode read
// @param name string  the execution id
MATCH (e:Execution {name: $name})
OPTIONAL MATCH (e)-[:TARGETS]->(n:Entity)
WITH e, collect(n.name) AS targets
RETURN e.name AS name, e.plan_id AS plan_id, e.outcome AS outcome, e.robot AS robot,
       e.reason AS reason, e.actions AS actions, e.violations AS violations,
       e.reroutes AS reroutes, e.max_grip_force_n AS max_grip_force_n,
       e.min_clearance_m AS min_clearance_m, e.max_tilt_deg AS max_tilt_deg,
       e.max_velocity_mps AS max_velocity_mps, e.duration_s AS duration_s,
       e.distance_m AS distance_m, e.started_at AS started_at, e.ended_at AS ended_at,
       targets
