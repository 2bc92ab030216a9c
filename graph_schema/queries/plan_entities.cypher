// What the words of a plan name: a node of that exact name, or the members of the
// category of that name (the objects IS_A it, directly or through subcategories).
// @mode read
// @param terms list  candidate names (already normalized: lower case, underscores)
UNWIND $terms AS term
OPTIONAL MATCH (n:Entity {name: term})
OPTIONAL MATCH (:Category {name: term})<-[:IS_A*1..8]-(m:Entity)
WHERE NOT m:Category
WITH term, n, collect(DISTINCT m.name) AS members
RETURN term, n.name AS name, members
