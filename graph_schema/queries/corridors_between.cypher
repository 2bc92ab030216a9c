// Which of the given location pairs a corridor joins (either direction): what an
// obstacle observation `between: [a, b]` must name.
// @mode read
// @param pairs list  [[a, b], ...] location names
UNWIND $pairs AS pair
MATCH (a:Entity:Location {name: pair[0]})-[:CONNECTED_TO]-(b:Location {name: pair[1]})
RETURN DISTINCT a.name AS source, b.name AS target
