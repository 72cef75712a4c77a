# Turns after the robot spoke or acted: answers to an offer, corrections, retries, thanks.
#
# Written by hand; read by manigpt_bt/data/phrasing.py (docs/data.md, "Language").
# `groups`: human-side templates by group, each in up to three sets: `first`, `added` (round 11,
# used with --more-templates; ids <group>.b.<nnn>) and `extra` (round 20, with --extra-templates;
# ids <group>.c.<nnn>). A template's id is its place in its set (<group>.<nnn> in `first`), and the
# test split holds out whole ids: add a template at the end of its set, never in the middle, or every
# later id and the held-out draw move. [a|b|] alternations, {slot} fields (manigpt_bt/data/templating.py).

groups:
  'yes':
    first:
    - yes[ please|].
    - yep.
    - yeah[, sure|, go on|].
    - sure[, go ahead|, why not|].
    - that'd be [great|lovely|perfect].
    - '[please|yes please] do.'
    - ok[ay|], yes.
    - '[absolutely|definitely|of course].'
    - yes, that's [it|the one|what I need].
    - '[sounds good|sounds great|sounds perfect].'
    - '[go for it|go ahead|do it].'
    - yes, [thank you|thanks].
    - '[mm|mhm|uh huh], yes.'
    - '[perfect|great|brilliant], thanks.'
    - yeah that [works|would work|would help].
    - '[sure thing|you bet|alright then].'
    - that [would be|sounds] [perfect|ideal|exactly right].
    - '[yes|yeah], [hand it over|pass it over|bring it].'
    - '[oh|ah] yes, [good idea|that''s a good idea].'
    - '[I guess so|i suppose|why not], yes.'
    - y
    - '[ya|yup|yea], [please|thanks].'
    - '[yes|yeah], I''d [like|love] that.'
    - '[that''s exactly|exactly] what I [wanted|was after|needed].'
    - '[please|yes], [that''d help|that would help].'
    - '[ok|okay|fine], [let''s do that|give it to me].'
    - '[please|yes please|yes], go ahead.'
    - '[do it|do that|go on then], [please|thanks|].'
    - '[alright|all right|okay], [go on|go for it].'
    - '[that''s right|correct|right], [please|thanks|].'
    - '[yes|yeah|yep], [pass it|give it|bring it] [here|over|to me].'
    - '[ooh|oh], yes please!'
    - '[yes|yeah], [that one|that''d do|that''ll do].'
    - '[please|pls|plz].'
    - '[mhm|uh-huh|yeah], [go on|sure].'
    - '[sure|ok], [why not|let''s try it|I''ll try it].'
    - '[that''s it|bingo|spot on]!'
    - '[yes|yeah], I think so.'
    - '[definitely|absolutely|totally], [yes|please].'
    - '[i''d like that|I would like that][, thanks|].'
    - '[go|yes], [hand it over|bring it over|pass it].'
    - '[si|oui|ja], [please|thanks].'
    - '[good shout|good call|nice one], yes.'
    - '[yes|yeah|sure], [that''s perfect|that''s great|that works].'
    - '[yes|yeah] [that''s the one|that''s it], [thanks|cheers|ta].'
    - '[please|yes], [if you would|if you can|if you don''t mind].'
    - '[yes|yeah|sure], thank you [so much|very much|].'
    added:
    - '[yeah|yep|yup|aye], [go on|go on then|why not]'
    - oh, that'd be [lovely|grand|brilliant|wonderful]
    - that's the one
    - perfect, hand it over
    - yes, that's [exactly|just] what I [need|was after|wanted]
    - '[ok|okay], [give it here|pass it over|let''s have it]'
    - mm-hm, yes
    - '[absolutely|definitely|of course], [thanks|ta|thank you]'
    - yes, I would, thank you very much
    - '[that would be|that''d be] [very kind|most kind] of you'
    - I'd love that
    - yes please, [that's it|that's the right one]
    - '[sounds good|sounds great|works for me]'
    - yeah, [bring it|chuck it] over
    - '[correct|right], that one'
    - spot on, yes
    - '[yes yes|yeah yeah], go on'
    - I would, [ta|cheers]
    - bang on, that's it
    - '[yes|yeah], if you don''t mind'
    - that's it, [lovely|cheers]
    - '[go ahead|carry on] and give it to me'
    - yes, that is the correct one, thank you
    - oh yes, [please|thanks]
    - ja, give please
    - yes, I take it
    - '[yeah|yes], that''ll do nicely'
    - I wouldn't say no
    - '[too right|you bet], mate'
    - yas, gimme
    - uh, [yeah|sure], that's fine
    - '[yes|yeah], I''ll [have|take] it'
    - indeed, [please|thank you]
    - that's the fella, yeah
    - '[oh, ]go on then, you''ve twisted my arm'
    - '[yes|yeah], pop it [here|over here|in my hand]'
    - ok, [that's|that one's] fine, give it
    - yeah, that's the very one, ta
    - yes, kindly pass it
    - '[deffo|defo], yeah'
    - '[mhm|yup], exactly that, hand it over when you''re ready'
    extra:
    - go on then[, ta|, thanks|]
    - '[oh |]that would be [lovely|great|brilliant|wonderful], thank you'
    - '[sure|yeah], hand it over'
    - yes, I'd [like that|love that|appreciate that][ very much|]
    - '[uh|um|erm], yeah, [ok|I guess|why not]'
    - '[sounds good|sounds great|perfect], [go ahead|go for it]'
    - '[ya|ye|yh|yas|yes pls|yes plz][ :)|]'
    - '[mhm|mm-hmm|uh-huh]'
    - '[oh |]yes, [if you don''t mind|if it''s no trouble]'
    - '[please|yes please], I was [just about to|going to] ask'
    - '[yes|yeah], that''s the one[ I need|]'
    - '[lovely|smashing|ace], [ta|cheers]'
    - '[why not|don''t mind if I do]'
    - '[that''s|that is] [very kind|kind] of you, [yes|thank you]'
    - '[👍|👌|yes 👍|ok 🙂]'
    - '[sure thing|you bet|you got it]'
    - '[ok|okay] [thanks|thank you|ty]'
    - yes, [that's exactly what I|just what I] [needed|was after]
    - I would, [thank you|thanks][ very much|]
    - '[yes|yeah], [I''d like it|I want it|I''ll take it]'
    - '[hell yeah|heck yes|oh yes]'
    - '[go ahead|do it|yes, go on]'
    - '[yes, |yeah, |][much|greatly] appreciated'
    - '[alright|all right] then'
    - yes please, I [can't reach it|can't quite reach|was struggling to reach it]
    - '[yeah|yes] I [could|can] use [that|it|one][ right now|]'
    - '[yes|yeah], [whenever you''re ready|quick as you like|no rush]'
    - '[that''d|that would] be a [big |]help[, thanks|]'
    - '[oh |]go on, [twist my arm|you''ve convinced me]'
    - '[yes|yeah], [just |][put it|leave it] [in my hand|next to me|right here]'
    - '[correct|affirmative|indeed]'
    - '[yes|oh yes], thank you so much[, dear|, love|]'
    - '[great|cool|nice], [yes|thanks]'
    - '[I''d|I would] be [grateful|much obliged][, yes|]'
    - '[sure|yeah], why [not|the heck not]'

  'no':
    first:
    - no[, thanks|, thank you|].
    - nope.
    - '[no|nah], [not that|not really|I don''t think so].'
    - '[not really|not quite|no, that''s not it].'
    - '[no|nah], that won''t [help|do|work].'
    - '[I''m good|I''m fine|I''m ok], [thanks|thank you].'
    - no, I don't [want|need] that.
    - '[hmm|um], no.'
    - '[nah|no], [something else|not that one].'
    - '[that''s not it|that''s not what I meant].'
    - no no.
    - '[not right now|maybe later|not now], [thanks|].'
    - '[no way|definitely not].'
    - '[no|nope], [I''d rather not|I don''t feel like it].'
    - '[that doesn''t help|that won''t help], sorry.'
    - '[wrong guess|not what I had in mind].'
    - no, never mind, I'll [wait|manage|go without|get it later].
    - '[nah|no], [it can wait|I changed my mind].'
    - no, I'll [sort it|get it] myself[ later|].
    - '[no|nah], I''m [fine for now|ok for now].'
    - '[nah|no|nope], [that''s not it|that''s not right|wrong one].'
    - '[no|nah], [don''t bother|don''t worry].'
    - '[not that|not for that|not that one], [no|sorry|thanks].'
    - '[no|nope|nah] [thank you|thanks|ta][, I''m ok|].'
    - '[i don''t think so|I doubt it|probably not].'
    - '[no|nah], [leave it|keep it].'
    - '[no|nah], [that''s no good|that''s useless].'
    - '[erm|um|uh], [no|not really].'
    - '[no|nope], [not what I need|not what I want|not what I''m after].'
    - '[no|nah], [something else maybe|maybe something else]?'
    - '[i''ll give it a miss|I''ll skip it], [thanks|thank you|].'
    added:
    - '[no|nah|nope], [thank you|thanks|cheers]'
    - not that[ one|]
    - no, [that's okay|that's alright|it's fine]
    - '[nah|no], you''re alright'
    - I'll pass[, thanks|]
    - '[hmm, ]no, not that one'
    - no, that's not [it|what I'm after|what I meant]
    - no, thank you, that won't be necessary
    - I don't think so, [no|thanks]
    - '[wrong one|not quite], no'
    - nope, not that
    - no, I'm all set
    - no need[, thanks|]
    - '[no ta|no ta, love]'
    - thanks, but no
    - nah, I'm sorted
    - '[no|nope], that''s not the one'
    - not for me, thanks
    - no, I'm fine without it
    - I'd rather not, thanks
    - no, no, [that's okay|don't worry]
    - not that, I don't want
    - no, is not what I need
    - negative
    - I'm good, mate, ta
    - hmm, no, I'll leave it
    - that's kind, but no, thank you
    - '[nah|no] fam, I''m good'
    extra:
    - '[no|nah|nope][ thanks|, thank you|]'
    - nah, I'm [alright|all right|good|fine][ thanks|]
    - no, [that's|it's] [ok|okay|fine][, thanks|]
    - not [right now|at the moment|just now][, thanks|]
    - no need[, thanks|, ta|]
    - '[hmm, |]not really'
    - '[no thank you|no thanks], [I''ve got one|I have one already|I''m sorted]'
    - '[I''ll|I will] pass[, thanks|]'
    - '[don''t worry|don''t bother|no worries], [I''m fine|I''ll manage|I can get it myself]'
    - '[maybe|perhaps] later'
    - nah [ur|you're] good
    - '[um|erm|uh], no, [I don''t think so|I''m ok]'
    - '[thanks|thank you], but no'
    - '[that''s|that is] kind of you, but [no|no thank you|I''m fine]'
    - '[leave it|just leave it|leave it there][, thanks|]'
    - no, I [don't need|won't need] [it|that][ after all|]
    - '[not for me|not for now], [thanks|ta]'
    - '[no|nah], [changed my mind|I''ve changed my mind]'
    - '[I''m alright|I''m fine] [for now|as I am]'
    - '[better not|probably not|I''d rather not]'
    - '[no no|oh no], [that''s fine|it''s fine], [really|honestly]'
    - '[no|nope], [all good|all sorted|I''m all set]'
    - '[you''re alright|you''re ok], [thanks|ta|love]'

  # {obj}: no, another object instead
  alternative:
    first:
    - no, {obj} instead.
    - '[actually|hmm], [I''d rather have|can I have|give me] {obj}.'
    - '[no|nah], [I want|I''d prefer] {obj}.'
    - not that, {obj}[ please|].
    - '[how about|what about] {obj} instead?'
    - '[rather|i''d rather] {obj}[, thanks|].'
    - no, [pass|give|hand] me {obj}.
    - '[no thanks|not that one], {obj} [would be better|is better|please].'
    - '[hmm,|um,] [make it|let''s go with] {obj}.'
    - '[I''d prefer|I''d like] {obj} [actually|instead].'
    - '[nope|no], just {obj}.'
    - '[can I get|could I get] {obj} instead?'
    - '{obj} [would be better|is what I want].'
    - '[no wait|oh wait], {obj}[ please|].'
    - '[no|nah], [swap|switch] it for {obj}.'
    - '[not that one|no thanks], [how about|what about] {obj}?'
    - '[i was thinking|I was after|I was hoping for] {obj}[ actually|].'
    - '[no|nah], [the|] {obj} [would do|would be good].'
    - '[meh|hmm], [rather|I''d rather go for] {obj}.'
    - '[no,|nope,] [bring|grab|get] {obj} [instead|then].'
    added:
    - '[no|nah], [give|pass] me {obj} instead'
    - actually, could I have {obj} instead?
    - I'd prefer {obj}, if that's okay
    - no thanks, but I'll take {obj}
    - '[nah|nope], {obj} [would be better|would be more useful]'
    - not that one. [could|can] you get me {obj}?
    - no, I was thinking more {obj}
    - '[hmm, ]not really, have you got {obj}?'
    - instead of that, [pass|hand] me {obj}
    - no, {obj} would do me better
    - I don't need that, I need {obj}
    - no, please give {obj} instead
    - not that, I want {obj}
    - nah, {obj}'d be better, mate
    - thank you, but I would prefer {obj}, kindly
    - no, I'll have {obj} [rather|instead]
    - mm, not that. {obj} instead, please
    - leave that, give me {obj}
    - no, that's no good to me. {obj}, if you can

  # {obj}: only one of two offered
  partial:
    first:
    - just {obj}[ please|, thanks|].
    - only {obj}[, thanks|].
    - '[just|only] {obj}, not the other.'
    - '{obj} [is enough|will do|is fine], thanks.'
    - '[I''ll just take|I''ll only need] {obj}.'
    - '[only|just] {obj} for now.'
    - '[hmm,|actually,] [only|just] {obj}.'
    - '[no need for both|not both], [just|only] {obj}.'
    - '[give me|I''ll have] {obj} [only|then].'
    - '[skip the other one|forget the other one], {obj} [please|is enough].'
    - '[i only need|I just need|all I need is] {obj}[, thanks|].'
    - '[leave the rest|forget the rest], {obj} [please|will do].'
    - '[one is enough|just one], {obj}.'
    - '{obj} [only|alone][ please|, thanks|].'
    - '[keep the other|not the other one], just {obj}.'
    added:
    - '{obj} will do, [leave|forget] the other one'
    - '[hmm, ]only {obj}, really'
    - '{obj}, [but not|not] the other'
    - 'just the one: {obj}'
    - I don't need both, {obj} is enough
    - only give me {obj}, please
    - '{obj} on its own, thanks'
    - just {obj}, ta, you can keep the other
    - '[can|could] I have just {obj}?'
    - '{obj} only, not both please'
    - nah, not both, {obj}'s all I want
    - only {obj} is needed, the other one no

  # {obj}: "no, I meant the fork"
  correction:
    first:
    - no, I meant {obj}.
    - '[sorry|oops], I meant {obj}.'
    - '[wrong one|not that one], I wanted {obj}.'
    - not that, {obj}[ please|].
    - '[actually|hmm], I [said|wanted|asked for] {obj}.'
    - '[no no|nope], {obj}.'
    - '[that''s the wrong thing|that''s not it], [I need|I want] {obj}.'
    - '[oh|ah], I [misspoke|got that wrong], [give me|I want] {obj}.'
    - '[can you swap|could you swap] that for {obj}?'
    - '[sorry,|my bad,] I [wanted|was after] {obj}.'
    - '[no, |]{obj}, not that.'
    - '[not quite|close], I [need|wanted] {obj}.'
    - '[hmm no|no wait], [could I have|can I get] {obj} instead?'
    - '[you got the wrong one|wrong thing], [I wanted|I asked for] {obj}.'
    - '[that''s not|not] what I asked for, [I wanted|I need] {obj}.'
    - '[swap|switch|change] that for {obj}[ please|].'
    - '[nope|no], [I said|I asked for] {obj}.'
    - '[uh,|um,] that''s not {obj}.'
    - '[take that back|put that back], [I wanted|I need] {obj}.'
    - '[i think you misheard|you misheard me], I [said|wanted] {obj}.'
    - '[can you|could you] [exchange|trade] that for {obj}?'
    - '[no|wrong], {obj} [please|is what I wanted].'
    added:
    - that's not it, I asked for {obj}
    - '[hmm, ]that''s the wrong thing. I need {obj}'
    - I said {obj}
    - '[nope|nah], {obj} is what I [wanted|meant]'
    - that isn't what I asked for, I wanted {obj}
    - no, I wanted {obj}, not this
    - '[eh|er], no, {obj}'
    - sorry, that's not right, can you get me {obj}?
    - no, this is wrong one. I want {obj}
    - '[not quite|close], but I meant {obj}'
    - that's not the one, is it? I wanted {obj}
    - no, love, {obj}
    - ah, no, I was asking for {obj}
    - wrong thing, mate, {obj}
    - you've given me the wrong one. I meant {obj}
    - this isn't it, I need {obj}, please
    - I'm afraid that's incorrect, I asked for {obj}
    - no, swap it, I meant {obj}
    - that's not the right one, I wanted {obj} instead

  # "the other one" when exactly one other object is like it
  other_one:
    first:
    - no, the other one.
    - '[sorry|oops], I meant the other one.'
    - '[the other one|other one] please.'
    - '[not that one|wrong one], the other.'
    - '[hmm,|actually,] [can I have|give me] the other one?'
    - no, I wanted the other one.
    - '[the other|the other one], [please|not that one].'
    - '[wrong one|nope], [the other|the other one] [please|thanks].'
    - '[can you|could you] [swap|switch] it for the other one?'
    - '[not|no, not] that one, the other one.'
    - I [meant|wanted|asked for] the other one[, sorry|].
    - '[other one|the other], [please|mate|thanks].'
    added:
    - '[not that|not this] one, the other'
    - the other one[, please|]
    - wrong one, I meant the other
    - '[oops|nope], other one'
    - no, the other one, [love|mate|pal]
    - that's the wrong one, [give|pass] me the other
    - not this, the other one I wanted
    - '[erm|um], the other one actually'
    - no, no, the other
    - this one is wrong, the other one please
    - nah, the other one, ta

  # after a failed grasp
  retry:
    first:
    - '[try|can you try|could you try] again[ please|]?'
    - '[have another go|give it another go|one more try].'
    - '[please|ok,] try again.'
    - '[try once more|again please].'
    - '[no worries,|that''s ok,] try again.'
    - '[go on|come on], try again.'
    - '[can you|could you] [have another try|try one more time]?'
    - '[it''s fine|that''s fine], [give it another shot|have another shot].'
    - '[I moved it|I''ve moved it closer], try again.'
    - '[once more|one more time], [please|]!'
    - '[keep trying|don''t give up], [please|you can do it].'
    - '[again|try it again], [carefully|slowly] this time.'
    - '[have|give it] [another|one more] [attempt|try|go][ please|].'
    - '[that''s ok|no problem], [try|do it] again.'
    - '[retry|try again|go again][, please|].'
    added:
    - yes, try again
    - '[give it|have] another [go|shot|try]'
    - go on, [try|have a go] again
    - yeah, one more [try|go]
    - please try once more
    - '[ok|okay], try it again'
    - no worries, just try again
    - yes, please have another attempt
    - '[sure|yeah], [give it another whirl|have another bash]'
    - keep trying[, you'll get it|]
    - yes, do try again, thank you
    - '[yeah|yes], try again, but [gently|carefully] this time'
    - yes, try one more time
    - yes, you can try again

  cancel:
    first:
    - never mind.
    - '[forget it|forget about it].'
    - '[it''s ok|that''s ok|no problem], [leave it|never mind].'
    - '[don''t worry about it|don''t bother].'
    - '[skip it|let''s skip it].'
    - '[oh well|ah well], never mind.'
    - '[no need|no worries], I''ll get it myself.'
    - '[leave it|just leave it], thanks.'
    - '[stop|cancel that|cancel], [please|thanks|].'
    - '[scratch that|forget I asked].'
    - '[don''t|no], [leave it|never mind].'
    - '[actually|oh], I don''t need it [any more|anymore|now].'
    - '[ignore that|ignore me], [sorry|never mind].'
    - '[it doesn''t matter|doesn''t matter], [thanks|forget it].'
    - '[no worries|all good], [leave it|forget it].'
    added:
    - never mind, leave it
    - '[actually, ]don''t worry about it'
    - '[oh, ]leave it, it''s fine'
    - '[it''s ok|it''s fine], I don''t need it anymore'
    - stop, I've changed my mind
    - don't bother[, thanks|]
    - '[never mind|forget it], I''ll get it myself'
    - actually, let's not
    - no, leave it, I'm not needing it now
    - please disregard my request
    - ah, forget about it, mate
    - it's alright, no need anymore

  thanks:
    first:
    - thanks!
    - thank you[ so much|].
    - '[cheers|ta].'
    - '[great|perfect|lovely], thanks.'
    - thanks a lot.
    - '[much appreciated|appreciate it].'
    - thank you, that's [great|perfect|all I needed].
    - '[awesome|brilliant|nice], thank you!'
    - thx
    - '[you''re a star|you''re the best], thanks.'
    - '[that''s all|that''s everything], thanks.'
    - thanks, [robot|buddy|mate].
    - '[ok|okay] thanks.'
    - '[ta|cheers] [very much|mate|love|pal|buddy].'
    - nice one[, thanks|, cheers|].
    - '[lovely|brilliant|perfect|great|smashing|champion|grand].'
    - '[got it|that''s it|all done], [thanks|cheers|ta].'
    - '[many thanks|much obliged|thanks kindly|thank you kindly].'
    - thanks [heaps|loads|a bunch|a million|so much].
    - '[ty|tysm|thank u|thnx|tnx|thnks|tq]'
    - '[that''s|that is] [great|perfect|lovely|spot on|just right], [ta|cheers|thanks].'
    - '[good job|well done|nicely done|good robot][, thanks|, ta|].'
    - '[you''re|you are] [a lifesaver|a legend|a gem|a star].'
    - '[i appreciate it|i really appreciate that|that''s really kind].'
    - '[oh|ah|ooh], [ta|thanks|cheers|lovely].'
    - '[brill|ace|sweet|cool|nice|neat], [ta|cheers|thanks].'
    - '[wonderful|fantastic|excellent|marvellous], thank you.'
    - '[that''ll do|that''ll do nicely|that''s what I wanted], [thanks|cheers|ta].'
    - '[merci|merci beaucoup|gracias|muchas gracias|danke|danke schön|grazie].'
    - '[thanks|cheers|ta] for that.'
    - '[yay|woo|yippee], [thanks|thank you|ta]!'
    - '[got it|got them|got that], [ta|thanks].'
    - '[thanks|thank you], [that helps|that''s a big help|you''ve saved me].'
    - '[cheers|ta|thanks]!'
    - '[ta|cheers], that''s [great|the one|perfect].'
    added:
    - brilliant, thanks
    - that's all I needed
    - thank you[ very much| so much|]
    - '[thanks|ta|cheers], [mate|love|pal]'
    - '[perfect|lovely|great], [thank you|thanks]'
    - that's [great|grand|perfect], cheers
    - thanks, that's [all|everything] for now
    - that's me sorted, [ta|cheers]
    - thanks, you're a star
    - '[brill|champion|sound], cheers'
    - lovely, that's all, thank you
    - thank you, that will be all
    - '[awesome|sweet], thanks'
    - cheers, that's me done
    - thanks, that's just what I needed
    - oh, that's wonderful, thank you, dear
    - thanks, I'm good now
    - '[thank you|thanks], nothing else'
    - bless you, thank you
    - thx, that's it
    - ok, thank you, all done
    - thanks, you've been very helpful
    - cheers, bud, I owe you one
    - thanks, I'm all set now
    - very good, thank you very much, that is all
    extra:
    - '[perfect|lovely|great], [cheers|thanks|ta]'
    - got it[, thanks|, ta|]
    - '[that''s|that is] [exactly|just] what I [needed|wanted][, thanks|]'
    - '[brilliant|fab|ace], [ta|cheers][ very much|]'
    - '[much|greatly] appreciated'
    - '[thanks|thank you], [that''s all|that''s everything|that''ll be all][ for now|]'
    - '[awesome|sweet|nice] [thanks|ty][ 🙏| 😊|]'
    - '[oh |]thank you, [dear|that''s very kind]'
    - '[ok|okay|alright], [thanks|ta], [bye|see you|catch you later]'
    - '[great|perfect], [I''m all set|I''m sorted|all good now]'
    - '[ahh |]that''s [the one|it], [thanks|cheers]'
    - '[lovely|wonderful], nothing else[, thanks|, thank you|]'
    - '[very kind of you|how kind], [thank you|thanks]'
    - '[you''re the best|you rock][ 😄|!|]'
    - '[ok|okay] [cool|great] [thx|thanks][ 👍|]'
    - '[done|sorted], [thanks|ta]'

lists:
  # A question about the offered object and the kind of answer (Writer's answer())
  offer_questions:
  - ask: '[is it|is that] clean?'
    answer: clean
  - ask: what colour is it?
    answer: colour
  - ask: what's it made of?
    answer: material
  - ask: '[is it|is that] heavy?'
    answer: heavy
  - ask: how big is it?
    answer: size
  - ask: '[is it|is that] safe?'
    answer: safe
  - ask: why that one?
    answer: why
  - ask: '[is it|is that] sharp?'
    answer: sharp
  - ask: where is it?
    answer: where
  - ask: hmm, are you sure that'll help?
    answer: why
  - ask: does it [show|have|come with] [the bus routes|a case|instructions|batteries] as well?
    answer: unsure
  - ask: how does it work?
    answer: unsure
  - ask: will it fit in my bag?
    answer: size
  - ask: is it [charged|full|new|mine]?
    answer: unsure
  - ask: '[is that|is it] the one [with the blue lid|from yesterday|my sister left]?'
    answer: unsure
  - ask: how long does it [last|take]?
    answer: unsure
  - ask: '[is it|is that] any good?'
    answer: unsure
