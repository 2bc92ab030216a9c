// Fewest-hop path between two locations over CONNECTED_TO*1..10 (the paper's
// location_path_query); among paths with as few hops, the shortest by distance, so
// the answer does not depend on the order the graph was built in. Portable text:
// FalkorDB needs the endpoints bound (WITH a, b) before allShortestPaths.
// Weighted, obstacle-aware routing is GET /ekg/path.
// @mode read
// @param source string  name of the start Location, e.g. kitchen
// @param target string  name of the end Location, e.g. living_room
MATCH (a:Location {name: $source}), (b:Location {name: $target})
WITH a, b
MATCH path = allShortestPaths((a)-[:CONNECTED_TO*1..10]->(b))
WITH path, reduce(d = 0.0, r IN relationships(path) | d + r.distance_m) AS distance_m
RETURN [n IN nodes(path) | n.name] AS path, length(path) AS hops, distance_m
ORDER BY distance_m, path
LIMIT 1
