<a>&#xFFFE;</a>
