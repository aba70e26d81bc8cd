<a b="a€b"/>
