#!/usr/bin/env python3
"""A small JSON Schema checker (Python standard library only) for the keywords the suite's
schemas use: type, enum, const, required, properties, additionalProperties, items,
minItems, maxItems, minimum, maximum, pattern, oneOf, anyOf, allOf. Any other validation
keyword is an error, so that a schema change cannot go unchecked silently.

    python3 conformance/tools/schema_check.py SCHEMA.json DOCUMENT.json   # exit 0 valid, 1 not
"""
import json
import re
import sys

ANNOTATIONS = {'$schema', '$id', 'title', 'description', '$comment', 'examples', 'default'}
TYPES = {
    'object': lambda v: isinstance(v, dict),
    'array': lambda v: isinstance(v, list),
    'string': lambda v: isinstance(v, str),
    'integer': lambda v: isinstance(v, int) and not isinstance(v, bool) or (isinstance(v, float) and v.is_integer()),
    'number': lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
    'boolean': lambda v: isinstance(v, bool),
    'null': lambda v: v is None,
}


class SchemaError(Exception):
    """The schema uses a keyword this checker does not implement."""


def errors(schema, value, where='$'):
    """Every place where `value` breaks `schema`, as 'path: what' strings (empty: valid)."""
    out = []
    if schema is True or schema == {}:
        return out
    if schema is False:
        return ['%s: no value is allowed here' % where]
    for key in schema:
        if key not in ANNOTATIONS and key not in CHECKS:
            raise SchemaError('unsupported schema keyword %r at %s' % (key, where))
    for key, rule in schema.items():
        if key in CHECKS:
            out += CHECKS[key](schema, rule, value, where)
    return out


def _type(schema, rule, value, where):
    names = rule if isinstance(rule, list) else [rule]
    if any(TYPES[n](value) for n in names):
        return []
    return ['%s: %s is not of type %s' % (where, json.dumps(value)[:60], ' or '.join(names))]


def _enum(schema, rule, value, where):
    return [] if value in rule else ['%s: %s is not one of %s' % (where, json.dumps(value)[:60], rule)]


def _const(schema, rule, value, where):
    return [] if value == rule else ['%s: must be %s' % (where, json.dumps(rule))]


def _required(schema, rule, value, where):
    if not isinstance(value, dict):
        return []
    return ['%s: missing property "%s"' % (where, k) for k in rule if k not in value]


def _properties(schema, rule, value, where):
    if not isinstance(value, dict):
        return []
    out = []
    for k, sub in rule.items():
        if k in value:
            out += errors(sub, value[k], '%s.%s' % (where, k))
    return out


def _additional(schema, rule, value, where):
    if not isinstance(value, dict):
        return []
    out = []
    for k in value:
        if k not in schema.get('properties', {}):
            if rule is False:
                out.append('%s: property "%s" is not allowed' % (where, k))
            else:
                out += errors(rule, value[k], '%s.%s' % (where, k))
    return out


def _items(schema, rule, value, where):
    if not isinstance(value, list):
        return []
    out = []
    for i, v in enumerate(value):
        out += errors(rule, v, '%s[%d]' % (where, i))
    return out


def _min_items(schema, rule, value, where):
    return ['%s: fewer than %d items' % (where, rule)] if isinstance(value, list) and len(value) < rule else []


def _max_items(schema, rule, value, where):
    return ['%s: more than %d items' % (where, rule)] if isinstance(value, list) and len(value) > rule else []


def _minimum(schema, rule, value, where):
    return ['%s: %s is below %s' % (where, value, rule)] if TYPES['number'](value) and value < rule else []


def _maximum(schema, rule, value, where):
    return ['%s: %s is above %s' % (where, value, rule)] if TYPES['number'](value) and value > rule else []


def _pattern(schema, rule, value, where):
    if isinstance(value, str) and not re.search(rule, value):
        return ['%s: %s does not match %s' % (where, json.dumps(value)[:60], rule)]
    return []


def _one_of(schema, rule, value, where):
    n = sum(1 for sub in rule if not errors(sub, value, where))
    return [] if n == 1 else ['%s: matches %d of the oneOf schemas, not 1' % (where, n)]


def _any_of(schema, rule, value, where):
    return [] if any(not errors(sub, value, where) for sub in rule) else ['%s: matches no anyOf schema' % where]


def _all_of(schema, rule, value, where):
    out = []
    for sub in rule:
        out += errors(sub, value, where)
    return out


CHECKS = {'type': _type, 'enum': _enum, 'const': _const, 'required': _required, 'properties': _properties,
          'additionalProperties': _additional, 'items': _items, 'minItems': _min_items, 'maxItems': _max_items,
          'minimum': _minimum, 'maximum': _maximum, 'pattern': _pattern, 'oneOf': _one_of, 'anyOf': _any_of,
          'allOf': _all_of}


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1]) as f:
        schema = json.load(f)
    with open(argv[2]) as f:
        doc = json.load(f)
    problems = errors(schema, doc)
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
