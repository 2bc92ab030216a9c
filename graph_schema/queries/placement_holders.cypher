// What the named entities stand on, are inside or are located in, and so on upward
// (16 levels): ingest refuses a placement that would close a cycle (a mug inside
// itself, a tray on the mug on the tray), which would leave the objects nowhere.
// @mode read
// @param names list  entity names
UNWIND $names AS nm
MATCH (:Entity {name: nm})-[:ON_TOP_OF|INSIDE|LOCATED_IN*0..16]->(n:Entity)
MATCH (n)-[:ON_TOP_OF|INSIDE|LOCATED_IN]->(p:Entity)
RETURN DISTINCT n.name AS child, p.name AS holder
