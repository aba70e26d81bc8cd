<a b="&#xFFFD;"/>
