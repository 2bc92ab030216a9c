// The scene's own record (not an Entity: it is not part of the world's graph).
// @mode write
// @param name string  the scene's name
// @param description string?  what it describes
// @param generation string  a new id for this load of the graph
CREATE (s:Scene {name: $name, generation: $generation})
SET s.description = $description
RETURN s.name AS name
