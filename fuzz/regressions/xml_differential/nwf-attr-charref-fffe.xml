<a b="&#xFFFE;"/>
