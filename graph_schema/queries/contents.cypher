// What the hazard rules look at around a plan's things: what is inside them (a fork in
// the microwave about to be started), and in the given rooms the things carrying one
// of the given tags (an oxygen cylinder in the room where a candle is lit).
// @mode read
// @param names list  the plan's things
// @param rooms list  the rooms the plan acts in
// @param tags list   the tags a rule's context asks the room about
OPTIONAL MATCH (o:Object)-[:INSIDE]->(c:Entity)
WHERE c.name IN $names
WITH collect(DISTINCT o.name) AS inside
OPTIONAL MATCH (p:Object)-[:ON_TOP_OF|INSIDE|LOCATED_IN*1..4]->(r:Location)
WHERE r.name IN $rooms AND any(t IN coalesce(p.tags, []) WHERE t IN $tags)
RETURN inside, collect(DISTINCT p.name) AS around
