// Every corridor with its state, and whether either end is blocked: the graph that
// weighted routing (GET /ekg/path) runs on.
// @mode read
MATCH (a:Location)-[c:CONNECTED_TO]->(b:Location)
RETURN a.name AS source, b.name AS target, c.distance_m AS distance_m,
       c.clearance_m AS clearance_m, coalesce(c.blocked, false) AS blocked,
       coalesce(a.blocked, false) AS source_blocked, coalesce(b.blocked, false) AS target_blocked,
       c.obstacles AS obstacles
