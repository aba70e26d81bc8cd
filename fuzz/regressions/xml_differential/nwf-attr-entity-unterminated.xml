<a b="&lt x"/>
