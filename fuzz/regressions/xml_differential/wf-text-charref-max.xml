<a>&#x10FFFF;</a>
