"""What the book's extensions share about a doctree node's place in the tree."""


def ancestors(node):
    """The node's parent, its parent's parent, … up to the document."""
    p = node.parent
    while p is not None:
        yield p
        p = p.parent
