<a>&AMP;</a>
