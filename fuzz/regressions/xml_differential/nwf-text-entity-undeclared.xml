<a>&undeclared;</a>
