<a b='say "hi"'/>
