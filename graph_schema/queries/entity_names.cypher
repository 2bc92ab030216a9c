// The names of every object, location and person: what a misspelt name is compared
// with to suggest what was meant.
// @mode read
MATCH (n:Entity)
WHERE n:Object OR n:Location OR n:Human
RETURN n.name AS name
ORDER BY name
