// The name and description of the loaded scene.
// @mode read
MATCH (s:Scene)
RETURN s.name AS name, s.description AS description
