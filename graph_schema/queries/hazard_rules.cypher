// The hazard rules (as `hazards` gives them) and the generation of the scene they
// belong to, in one row of one query: a scene load swaps the whole graph at once, so
// the two always agree, and what is kept by generation never holds another load's rules.
// @mode read
OPTIONAL MATCH (s:Scene)
WITH s.generation AS generation
OPTIONAL MATCH (h:Hazard)
OPTIONAL MATCH (h)-[:HAZARD_WITH]->(x:Entity)
WITH generation, h, collect(x.name) AS involves
RETURN generation, collect(CASE WHEN h IS NULL THEN NULL ELSE
  {name: h.name, severity: h.severity, properties: properties(h), involves: involves}
END) AS hazards
