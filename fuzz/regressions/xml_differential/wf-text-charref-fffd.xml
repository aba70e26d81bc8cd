<a>&#xFFFD;</a>
