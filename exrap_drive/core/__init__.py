"""The ExRAP core: memory, retrieval, interpretation, query evaluation and planning.

Nothing here knows which world it runs in; environments hand it a Vocabulary and a WorldModel.
"""
