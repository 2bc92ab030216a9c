// Record (or update) an execution trace: what the bridge ran, what it measured and
// how it ended. The plan's Task, when the graph has one by the plan's id, gets an
// EXECUTED_AS edge; every object and location the actions named gets a TARGETS edge.
// @mode write
// @param name string        the execution id
// @param plan_id string
// @param properties map     flat: outcome, robot, metrics, the actions as text
// @param targets list       names the actions acted on
MERGE (e:Entity:Execution {name: $name})
SET e += $properties, e.plan_id = $plan_id
WITH e
OPTIONAL MATCH (t:Task {name: $plan_id})
FOREACH (_ IN CASE WHEN t IS NULL THEN [] ELSE [1] END | MERGE (t)-[:EXECUTED_AS]->(e))
WITH e
UNWIND (CASE WHEN size($targets) = 0 THEN [null] ELSE $targets END) AS target
OPTIONAL MATCH (n:Entity {name: target})
FOREACH (_ IN CASE WHEN n IS NULL THEN [] ELSE [1] END | MERGE (e)-[:TARGETS]->(n))
RETURN count(DISTINCT e) AS recorded
