<a b="it's"/>
