// The name and description of the loaded scene, and its generation: a new id at every
// load, so what is keyed by it (observation dedup) never outlives the graph.
// @mode read
MATCH (s:Scene)
RETURN s.name AS name, s.description AS description, s.generation AS generation
