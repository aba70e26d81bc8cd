<a b="a<b"/>
