"""Reading people's language: reminders and task requests.

A pretrained sentence encoder (all-MiniLM-L6-v2, shipped in a wheel, offline) gives every text a
vector; trained heads on those vectors make the decisions (reminder kind, constraint type,
polarity, which task a request asks for); grounding ties phrases to the scene's objects. The
older grammars are features and fast paths beside the heads, never the only reader.
"""
