<a b="café"/>
