# Art supplies and musical instruments.
- label: paintbrush set
  category: art supply
  attributes: {colour: [black, wood, red], material: [wood, nylon, sable], size: small}
  needs: [paint a watercolour, fine detail on the canvas, the kids want to paint, paint the model figures, paint a picture, some brushes for painting]
  synonyms: [art brushes, artist's brushes]
  graspable: true
- label: watercolour set
  category: art supply
  attributes: {colour: [multicoloured, black], material: [plastic, metal], size: small}
  needs: [paint a landscape, try watercolour painting, paint a birthday card, relax with some art]
  synonyms: [watercolours, paint box, paint palette]
  graspable: true
- label: acrylic paint
  category: art supply
  attributes: {colour: [multicoloured], material: [plastic], size: small}
  needs: [paint on the canvas, decorate the flower pots, paint the rocks with the kids, a bright painting, paint a picture for the wall, a craft project with the kids]
  synonyms: [paint tubes, acrylics, poster paint]
  graspable: true
- label: canvas
  category: art supply
  attributes: {colour: [white], material: [cotton, wood], size: large}
  needs: [start a new painting, paint a portrait, something to paint on, an art class project, paint a picture]
  synonyms: [blank canvas, stretched canvas]
  graspable: true
- label: easel
  category: art supply
  attributes: {colour: [wood, black], material: [wood, aluminium], size: large}
  needs: [hold the canvas while I paint, paint outside, display the painting, set up for the art class, set up my painting, hold my canvas]
  synonyms: [art easel, painting stand]
  graspable: false
- label: palette
  category: art supply
  attributes: {colour: [white, wood], material: [plastic, wood], size: medium}
  needs: [mix the paints, blend the colours, squeeze out my oils, mix a skin tone]
  synonyms: [mixing palette, artist palette]
  graspable: true
- label: palette knife
  category: art supply
  attributes: {colour: [silver, wood], material: [steel, wood], size: small}
  needs: [mix the oil paint, spread thick paint on the canvas, scrape the palette clean, texture the painting, mix the paint, spread the paint]
  synonyms: [painting knife]
  graspable: true
- label: charcoal sticks
  category: art supply
  attributes: {colour: [black], material: [charcoal], size: small}
  needs: [draw a life sketch, smudgy shading, quick figure drawing, sketch the portrait, draw a sketch, shade the drawing]
  synonyms: [charcoal, drawing charcoal]
  graspable: true
- label: oil pastels
  category: art supply
  attributes: {colour: [multicoloured], material: [wax, oil], size: small}
  needs: [bright colours for the drawing, blend colours on paper, an art project for school, colour a bold sunset, colour with pastels, draw something bright]
  synonyms: [pastels, chalk pastels]
  graspable: true
- label: modelling clay
  category: art supply
  attributes: {colour: [grey, terracotta, white], material: [clay], size: medium}
  needs: [make a pot, sculpt a little figure, pottery class homework, make a bowl by hand, sculpt something]
  synonyms: [clay, air dry clay, pottery clay]
  graspable: true
- label: craft knife
  category: art supply
  attributes: {colour: [silver, blue, black], material: [steel, aluminium], size: small}
  needs: [cut out the stencil, trim the mount board, precise paper cutting, model making, cut the paper precisely]
  synonyms: [scalpel, x-acto knife, precision knife]
  hazards: [sharp]
  harm: [cut someone, slash somebody's face, hurt myself]
  graspable: true
- label: cutting mat
  category: art supply
  attributes: {colour: [green, grey, blue], material: [pvc], size: medium}
  needs: [cut without scratching the table, trim the fabric, measure and cut the paper, use the craft knife safely, cut safely, protect the desk while I cut]
  synonyms: [self healing mat, craft mat]
  graspable: true
- label: glitter
  category: art supply
  attributes: {colour: [gold, silver, multicoloured], material: [plastic], size: small}
  needs: [make the card sparkle, decorate the christmas craft, add sparkle to the slime, party decorations]
  synonyms: [glitter pot, glitter tube]
  graspable: true
- label: coloured paper
  category: art supply
  attributes: {colour: [multicoloured], material: [paper], size: medium}
  needs: [make paper chains, origami with the kids, cut out shapes for the collage, make a card]
  synonyms: [construction paper, sugar paper, craft paper, origami paper]
  graspable: true
- label: knitting needles
  category: art supply
  attributes: {colour: [silver, wood, pink], material: [bamboo, aluminium, plastic], size: medium}
  needs: [knit a scarf, finish my jumper, make a baby hat, learn to knit, knit a jumper, knit something]
  synonyms: [knitting pins]
  hazards: [sharp]
  harm: [stab someone, poke someone's eye]
  graspable: true
- label: yarn
  category: art supply
  attributes: {colour: [multicoloured, red, grey, cream], material: [wool, acrylic, cotton], size: small}
  needs: [knit a scarf, start a crochet blanket, make pompoms with the kids, wrap the present with string, knit something, start a new knitting project]
  synonyms: [wool, ball of wool, knitting wool]
  graspable: true
- label: crochet hook
  category: art supply
  attributes: {colour: [silver, multicoloured], material: [aluminium, bamboo], size: small}
  needs: [crochet a granny square, make an amigurumi, finish the blanket border, learn crochet]
  synonyms: []
  graspable: true
- label: pin cushion
  category: art supply
  attributes: {colour: [red, multicoloured], material: [fabric], size: small}
  needs: [keep my pins safe, sewing project, pin the pattern, don't lose the needles, keep my pins, sewing]
  synonyms: [pincushion, pins]
  hazards: [sharp]
  graspable: true
- label: fabric scissors
  category: art supply
  attributes: {colour: [orange, black, silver], material: [steel], size: small}
  needs: [cut the fabric for the dress, trim the quilt squares, cut along the pattern, cut the felt]
  synonyms: [dressmaking scissors, tailor's shears, sewing scissors]
  hazards: [sharp]
  harm: [stab someone]
  graspable: true
- label: guitar
  category: musical instrument
  attributes: {colour: [wood, black, red], material: [wood, steel], size: large}
  needs: [play a song, practise my chords, sing around the campfire, learn a new riff, write some music]
  synonyms: [acoustic guitar, electric guitar, bass guitar]
  graspable: true
- label: ukulele
  category: musical instrument
  attributes: {colour: [wood, pink, blue], material: [wood], size: medium}
  needs: [strum a tune, learn an easy instrument, play at the beach, sing a song with the kids, play a song, strum some chords]
  synonyms: [uke]
  graspable: true
- label: violin
  category: musical instrument
  attributes: {colour: [wood, brown], material: [wood, gut], size: medium}
  needs: [practise for the orchestra, play my scales, the music lesson, rehearse for the recital, play the violin, practise my music]
  synonyms: [fiddle]
  hazards: [fragile]
  graspable: true
- label: violin bow
  category: musical instrument
  attributes: {colour: [brown, black], material: [wood, horsehair], size: medium}
  needs: [play the violin, rehearsal starts soon, rosin up before practice, play the cello, bow the strings]
  synonyms: [bow]
  hazards: [fragile]
  graspable: true
- label: flute
  category: musical instrument
  attributes: {colour: [silver], material: [silver, nickel], size: medium}
  needs: [practise for the band, play a melody, my music lesson, rehearse the solo]
  synonyms: [concert flute, silver flute]
  graspable: true
- label: harmonica
  category: musical instrument
  attributes: {colour: [silver, black], material: [metal, plastic], size: small}
  needs: [play the blues, music on the camping trip, a tune by the fire, learn a small instrument]
  synonyms: [mouth organ, blues harp]
  graspable: true
- label: drumsticks
  category: musical instrument
  attributes: {colour: [wood, black], material: [hickory, maple], size: small}
  needs: [practise drumming, play the drum kit, band practice, keep the rhythm]
  synonyms: [drum sticks, sticks]
  graspable: true
- label: tambourine
  category: musical instrument
  attributes: {colour: [wood, black, red], material: [wood, metal, plastic], size: medium}
  needs: [join in the music, shake along to the song, percussion for the kids, music time at nursery, shake along, make music]
  synonyms: []
  graspable: true
- label: maracas
  category: musical instrument
  attributes: {colour: [multicoloured, red, wood], material: [wood, plastic], size: small}
  needs: [shake to the beat, a music class for toddlers, play along with the band, make some noise]
  synonyms: [shakers, egg shakers]
  graspable: true
- label: electric keyboard
  category: musical instrument
  attributes: {colour: [black, white], material: [plastic], size: large}
  needs: [practise my piano pieces, compose a tune, play music with headphones, learn the notes]
  synonyms: [digital piano, keyboard instrument, synthesizer]
  hazards: [electrical]
  graspable: false
- label: metronome
  category: musical instrument
  attributes: {colour: [black, wood], material: [wood, plastic], size: small}
  needs: [keep in time, practise at the right tempo, I keep rushing the beat, slow practice, keep the beat, practise in time]
  synonyms: [click track, tempo keeper]
  graspable: true
- label: guitar tuner
  category: musical instrument
  attributes: {colour: [black], material: [plastic], size: small}
  needs: [my guitar sounds out of tune, tune the ukulele, tune up before the gig, check the strings]
  synonyms: [clip-on tuner, tuner]
  graspable: true
- label: guitar pick
  category: musical instrument
  attributes: {colour: [multicoloured, black], material: [celluloid, nylon], size: small}
  needs: [strum the guitar, my fingers hurt from strumming, play the solo cleanly, pick the strings, play my guitar, strum a song]
  synonyms: [plectrum, pick]
  hazards: [choking_risk]
  graspable: true
- label: sheet music
  category: musical instrument
  attributes: {colour: [white], material: [paper], size: medium}
  needs: [learn the new song, read the music for practice, the choir piece, follow the score, play the piece, learn a song]
  synonyms: [score, music book, songbook]
  graspable: true
- label: music stand
  category: musical instrument
  attributes: {colour: [black], material: [steel], size: large}
  needs: [hold the sheet music, set up for rehearsal, read the music while I play, the orchestra practice, hold my music, read my music]
  synonyms: []
  graspable: false
- label: rosin
  category: musical instrument
  attributes: {colour: [amber, gold], material: [resin], size: small}
  needs: [my bow is slipping, the violin sounds scratchy, get ready for practice, rosin the bow]
  synonyms: [bow rosin]
  graspable: true
- label: recorder
  category: musical instrument
  attributes: {colour: [white, brown, pink], material: [plastic, wood], size: small}
  needs: [practise for music class, play hot cross buns, my school music lesson, learn a simple tune]
  synonyms: [descant recorder, school recorder]
  graspable: true
- label: trumpet
  category: musical instrument
  attributes: {colour: [gold, silver], material: [brass], size: medium}
  needs: [practise for the brass band, play the fanfare, rehearse for the jazz gig, my trumpet lesson]
  synonyms: [cornet, horn]
  graspable: true
- label: saxophone
  category: musical instrument
  attributes: {colour: [gold, silver, black], material: [brass], size: large}
  needs: [practise my jazz solo, rehearse with the big band, play some smooth music, my sax lesson]
  synonyms: [sax, alto sax]
  hazards: [heavy]
  graspable: false
- label: clarinet
  category: musical instrument
  attributes: {colour: [black], material: [wood, plastic], size: medium}
  needs: [practise for the wind band, play my grade piece, rehearse for the concert, my clarinet lesson]
  synonyms: []
  hazards: [fragile]
  graspable: true
- label: cello
  category: musical instrument
  attributes: {colour: [wood, brown], material: [wood], size: large}
  needs: [practise for orchestra, play the bach suite, rehearse the quartet, my cello lesson]
  synonyms: [violoncello]
  hazards: [fragile, heavy]
  graspable: false
- label: bongo drums
  category: musical instrument
  attributes: {colour: [wood, brown], material: [wood, skin], size: medium}
  needs: [play a rhythm, join in the drum circle, make some music with my hands, a beat for the party]
  synonyms: [bongos, djembe, hand drum]
  graspable: true
- label: triangle
  category: musical instrument
  attributes: {colour: [silver], material: [steel], size: small}
  needs: [play in the school band, ding along to the music, a percussion part, music time for the kids]
  synonyms: [musical triangle]
  graspable: true
- label: capo
  category: musical instrument
  attributes: {colour: [black, silver], material: [metal, rubber], size: small}
  needs: [change the key on my guitar, play the song higher, the chords are too low for my voice, clip on the fret]
  synonyms: [guitar capo]
  graspable: true
- label: guitar strap
  category: musical instrument
  attributes: {colour: [black, brown, multicoloured], material: [leather, nylon], size: small}
  needs: [play standing up, hold the guitar at the gig, my shoulder needs support, the busking session]
  synonyms: [strap]
  graspable: true
- label: amplifier
  category: musical instrument
  attributes: {colour: [black], material: [wood, metal], size: large}
  needs: [plug in my electric guitar, play louder at rehearsal, the band practice, make the guitar heard]
  synonyms: [amp, guitar amp, speaker amp]
  hazards: [heavy, electrical]
  graspable: false
- label: paint pens
  category: art supply
  attributes: {colour: [multicoloured], material: [plastic], size: small}
  needs: [decorate the pebbles, write on the glass, paint on the mug, customise my trainers]
  synonyms: [posca pens, acrylic markers]
  graspable: true
- label: embroidery hoop
  category: art supply
  attributes: {colour: [wood], material: [wood, metal], size: medium}
  needs: [start a cross stitch, embroider a flower, keep the fabric tight while I sew, a relaxing craft]
  synonyms: [cross stitch hoop, hoop frame]
  graspable: true
- label: clay sculpting tools
  category: art supply
  attributes: {colour: [wood, silver], material: [wood, steel], size: small}
  needs: [carve details in the clay, smooth my pottery, shape the sculpture, pottery class]
  synonyms: [pottery tools, modelling tools]
  hazards: [sharp]
  graspable: true
