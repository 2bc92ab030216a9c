// The things of the given kinds of the knowledge base (a plan saying "side table" or
// "rubbish bin" means the objects of kind table or trash_bin, whatever their names).
// @mode read
// @param kinds list  kind names
MATCH (o:Object)
WHERE o.kind IN $kinds
RETURN o.kind AS kind, collect(o.name) AS names
