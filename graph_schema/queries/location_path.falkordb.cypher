// Fewest-hop path between two locations over CONNECTED_TO*1..10 (the paper's
// location_path_query, FalkorDB dialect: shortestPath only inside WITH/RETURN).
// Weighted, obstacle-aware routing is GET /ekg/path.
// @mode read
// @param source string  name of the start Location, e.g. kitchen
// @param target string  name of the end Location, e.g. living_room
MATCH (a:Location {name: $source}), (b:Location {name: $target})
WITH shortestPath((a)-[:CONNECTED_TO*1..10]->(b)) AS path
WHERE path IS NOT NULL
RETURN [n IN nodes(path) | n.name] AS path, length(path) AS hops,
       reduce(d = 0.0, r IN relationships(path) | d + r.distance_m) AS distance_m
