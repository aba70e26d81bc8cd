<a b="a>b"/>
