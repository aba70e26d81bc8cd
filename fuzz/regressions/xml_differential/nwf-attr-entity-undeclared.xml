<a b="&undeclared;"/>
