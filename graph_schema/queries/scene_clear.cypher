// Delete the whole graph (used inside the scene-replacing transaction on Neo4j).
// @mode write
MATCH (n)
DETACH DELETE n
