<a b="a & b"/>
