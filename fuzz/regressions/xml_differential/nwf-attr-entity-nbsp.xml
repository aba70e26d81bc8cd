<a b="&nbsp;"/>
